// sphDecompose: splits a case into subdomains for a parallel run, like OpenFOAM's decomposePar
// (share/docs/sphDecompose.md, share/docs/parallel.md).
//
// Reads system/decomposeParDict and the particles of the start time (or -time / -latestTime);
// Zoltan partitions the occupied cells of the solver's neighbour grid, weighted by the cost
// of each kind of particle; writes processor<k>/<t>/particles, one file per subdomain and time.
// With -report N1,N2,... it writes no processor folder: for each subdomain count, the
// imbalance and the halo the parallel run would exchange, on stdout and in
// postProcessing/decompose/<t>/report.dat.
#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/DecomposedCase.hpp"
#include "io/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "io/ToolCommandLine.hpp"
#include "parallel/CaseGrid.hpp"
#include "parallel/CellOwners.hpp"
#include "parallel/CellPartition.hpp"
#include "parallel/DecomposeSettings.hpp"
#include "parallel/DecompositionSummary.hpp"
#include "parallel/HaloExchange.hpp"
#include "parallel/HaloTraffic.hpp"
#include "parallel/MpiSession.hpp"
#include "parallel/OccupiedCells.hpp"
#include "parallel/SubdomainParticles.hpp"
#include "solver/CaseSetup.hpp"
#include "solver/RunControl.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace sph;
namespace fs = std::filesystem;

namespace {

namespace po = boost::program_options;

// -report's largest count: the counting is quadratic in the ranks (each rank scans every
// other's send list), and a larger value is more likely a typo than a plan.
constexpr int kMostReportedSubdomains = 65536;

/// -report's list "64,128,256": each an integer in [1, kMostReportedSubdomains].
std::vector<int> parseSubdomainCounts(const std::string& list) {
  const auto bad = [&](const std::string& item) {
    const std::string what = item.empty() ? "an empty entry" : "'" + item + "'";
    return InputError("-report " + list + ": " + what + " is not a subdomain count (a " +
                      "comma-separated list of integers from 1 to " +
                      std::to_string(kMostReportedSubdomains) + ", e.g. 64,128,256)");
  };
  std::vector<int> counts;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    long value = 0;
    try {
      value = std::stol(item, &used);
    } catch (const std::exception&) {
      throw bad(item);
    }
    if (used != item.size() || value < 1 || value > kMostReportedSubdomains) throw bad(item);
    counts.push_back(static_cast<int>(value));
  }
  if (counts.empty() || list.back() == ',') throw bad(counts.empty() ? list : "");
  return counts;
}

/// The time a parallel run would start from (controlDict's startFrom), or the selected ones.
std::vector<TimeDirectory> timesToDecompose(const ToolCommandLine& cl, const CaseDirectory& c) {
  if (cl.timesSelected()) return cl.selectedTimes();
  const RunControl control =
      RunControl::fromDictionary(Dictionary::fromFile(c.systemFile("controlDict")));
  return {startTimeDirectory(c, control)};
}

void printSummary(const DecompositionSummary& s) {
  for (std::size_t k = 0; k < s.subdomains.size(); ++k) {
    const SubdomainLoad& l = s.subdomains[k];
    std::printf("  %-12s %9zu particles (%zu water, %zu soil, %zu wall: %zu far) in %zu cells, "
                "weight %.1f %%\n",
                processorName(static_cast<int>(k)).c_str(), l.particles(), l.particlesByRole[0],
                l.particlesByRole[1], l.particlesByRole[2], l.farWalls, l.cells,
                100.0 * s.share(k));
  }
  std::printf("  imbalance (largest weight / mean) %.3f\n", s.imbalance());
  if (const std::size_t empty = s.emptySubdomains(); empty > 0)
    std::printf("  warning: %zu of %zu subdomains hold no particle (more subdomains than "
                "occupied cells, or cells too heavy to share): their files are empty\n",
                empty, s.subdomains.size());
}

template <int Dim>
void decompose(const CaseDirectory& c, const TimeDirectory& t, const DecomposeSettings& settings,
               const std::function<void()>& beforeFirstWrite) {
  ParticleFileInfo info;
  ParticleSet<Dim> p = readParticles<Dim>(t.path / "particles", &info);
  const CaseGrid<Dim> grid = caseGrid<Dim>(c, p);
  const OccupiedCells<Dim> cells = occupiedCells(grid.cells, p, settings.weights);
  const int parts = settings.numberOfSubdomains;
  const std::vector<int> ownerOfCell = partitionCells(cells, parts, settings.method);
  std::vector<int> ownerOfParticle(p.owned);
  for (std::size_t i = 0; i < p.owned; ++i)
    ownerOfParticle[i] = ownerOfCell[cells.slotOfParticle[i]];

  std::string shape;
  for (int d = 0; d < Dim; ++d)
    shape += (d ? " x " : "") + std::to_string(grid.cells.dims()[d] - 2);
  std::printf("time %s: %zu particles (%dD) in %zu of %s cells of 2h = %.4g m\n", t.name.c_str(),
              p.owned, Dim, cells.cell.size(), shape.c_str(), 2.0 * grid.h);
  printSummary(summarise(p, ownerOfParticle, cells, ownerOfCell, parts));

  const std::vector<ParticleSet<Dim>> sets = splitByOwner(p, ownerOfParticle, parts);
  beforeFirstWrite();
  for (int k = 0; k < parts; ++k)
    writeParticles(c.root() / processorName(k) / t.name / "particles",
                   sets[static_cast<std::size_t>(k)], info.time, info.step);
  std::fflush(stdout);
}

/// One row of the report: the partition into `parts` and its halo.
struct ReportRow {
  int parts = 0;
  DecompositionSummary load;
  HaloSummary halo;
  std::size_t windowMax = 0; // the most cells a rank's window holds (parallel/CellOwners)
  double windowMean = 0.0;
  double seconds = 0.0;
};

template <int Dim>
ReportRow reportRow(const CaseGrid<Dim>& grid, const ParticleSet<Dim>& p,
                    const OccupiedCells<Dim>& cells, const DecomposeSettings& settings, int parts) {
  const auto start = std::chrono::steady_clock::now();
  ReportRow row;
  row.parts = parts;
  const std::vector<int> ownerOfCell = partitionCells(cells, parts, settings.method);
  std::vector<int> ownerOfParticle(p.owned);
  for (std::size_t i = 0; i < p.owned; ++i)
    ownerOfParticle[i] = ownerOfCell[cells.slotOfParticle[i]];
  row.load = summarise(p, ownerOfParticle, cells, ownerOfCell, parts);
  const std::vector<int> cellOwner = cellOwnersOfPartition(grid.cells, cells, ownerOfCell);
  row.halo =
      summariseHalo(haloOfPartition(grid.cells, cellOwner, p.position, ownerOfParticle, parts));
  for (const CellList<Dim>& window : rankWindows<Dim>(grid.cells, cellOwner, parts)) {
    row.windowMax = std::max(row.windowMax, window.cellCount());
    row.windowMean += static_cast<double>(window.cellCount()) / parts;
  }
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

/// The table of stdout and report.dat: one line a subdomain count, under a header line
/// that names its columns (share/docs/sphDecompose.md).
const char* const kReportColumns = "# ranks  empty imbalance  particles  haloTotal  haloMax  "
                                   "haloMean fraction fracMax nbrMax nbrMean   bytesMax "
                                   "  bytesTotal windowMax windowMean";

std::string reportLine(const ReportRow& r, const HaloItemBytes& bytes, std::size_t particles) {
  const HaloSummary& h = r.halo;
  char line[400];
  std::snprintf(line, sizeof line,
                "%7d %6zu %9.3f %10.0f %10.0f %8zu %9.0f %8.4f %7.4f %6d %7.2f %10zu %12zu %9zu "
                "%10.0f",
                r.parts, r.load.emptySubdomains(), r.load.imbalance(),
                static_cast<double>(particles) / r.parts,
                h.fraction * static_cast<double>(particles), h.maxCopies, h.meanCopies, h.fraction,
                h.maxFraction, h.maxDestinations, h.meanDestinations, h.maxItems * bytes.refresh,
                h.totalItems * bytes.refresh, r.windowMax, r.windowMean);
  return line;
}

template <int Dim>
void report(const CaseDirectory& c, const TimeDirectory& t, const DecomposeSettings& settings,
            const std::vector<int>& counts) {
  ParticleSet<Dim> p = readParticles<Dim>(t.path / "particles");
  const CaseGrid<Dim> grid = caseGrid<Dim>(c, p);
  const OccupiedCells<Dim> cells = occupiedCells(grid.cells, p, settings.weights);
  const bool soil = std::find(p.role.begin(), p.role.end(), Role::Soil) != p.role.end();
  const HaloItemBytes bytes = haloItemBytes<Dim>(soil);

  std::ostringstream head;
  head << "# sphDecompose -report: " << c.root().string() << ", time " << t.name << ", " << p.owned
       << " particles (" << Dim << "D) in " << cells.cell.size() << " occupied of "
       << grid.cells.cellCount() << " cells of 2h = " << 2.0 * grid.h << " m\n"
       << "# method " << methodName(settings.method) << ", weights water "
       << settings.weights[Role::Water] << " soil " << settings.weights[Role::Soil] << " wall "
       << settings.weights[Role::Wall] << " wallFar " << settings.weights.wallFar << "\n"
       << "# halo as sphSolve -parallel selects it (HaloExchange); bytes per halo copy: build "
       << bytes.build << ", refresh " << bytes.refresh << ", walls " << bytes.walls
       << "; migration left out\n"
       << "# per rank count: imbalance = largest weight / mean; particles a rank; halo copies "
          "in all, on the rank holding most, a rank on average; fraction = halo / owned, in all "
          "and the largest rank's; ranks a rank sends to, most and mean; bytes of one refresh, "
          "the most a rank sends or receives and all ranks' sum; cells of a rank's window (its "
          "grid in the run), most and mean\n"
       << kReportColumns << "\n";
  std::string table = head.str();
  std::printf("%s", table.c_str());
  std::fflush(stdout);
  double seconds = 0.0;
  for (const int parts : counts) {
    const ReportRow row = reportRow(grid, p, cells, settings, parts);
    const std::string line = reportLine(row, bytes, p.owned);
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
    table += line + "\n";
    seconds += row.seconds;
  }
  const fs::path file = c.root() / "postProcessing" / "decompose" / t.name / "report.dat";
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out << table;
  if (!out.flush()) throw RunError("could not write " + file.string());
  std::printf("wrote %s (%zu subdomain counts in %.1f s)\n", file.string().c_str(), counts.size(),
              seconds);
}

} // namespace

int main(int argc, char** argv) {
  return runTool("sphDecompose", [&] {
    // Zoltan needs MPI; this tool runs on one rank and writes every subdomain itself.
    MpiSession mpi(argc, argv);
    mpi.requireOneRank("sphDecompose");
    ToolCommandLine cl("sphDecompose", "Splits the case into subdomains for a parallel run "
                                       "(system/decomposeParDict -> processor<k>/<t>/particles).");
    cl.addOptions()("force", "replace the processor folders of an earlier decomposition");
    cl.addOptions()("report", po::value<std::string>()->value_name("N1,N2,..."),
                    "partition only, into each count of subdomains, and report the imbalance "
                    "and the halo (postProcessing/decompose/<t>/report.dat); writes no "
                    "processor folder");
    cl.addTimeOptions();
    if (!cl.parse(argc, argv)) return 0;

    const CaseDirectory c = cl.caseDirectory();
    const DecomposeSettings settings =
        DecomposeSettings::fromFile(c.systemFile("decomposeParDict"));
    const std::vector<TimeDirectory> times = timesToDecompose(cl, c);
    if (cl.has("report")) {
      const std::vector<int> counts = parseSubdomainCounts(cl.get<std::string>("report"));
      for (const TimeDirectory& t : times) {
        if (readParticleHeader(t.path / "particles").dimension == 2)
          report<2>(c, t, settings, counts);
        else
          report<3>(c, t, settings, counts);
      }
      return 0;
    }
    const std::vector<fs::path> earlier = processorDirectories(c);
    if (!earlier.empty() && !cl.has("force"))
      throw InputError(c.root().string() + " already holds " + earlier.front().filename().string() +
                       (earlier.size() > 1 ? " ... " + earlier.back().filename().string() : "") +
                       " of a decomposition: sphDecompose replaces them only with -force (or "
                       "remove them; sphReconstruct first to keep their results)");

    std::printf("sphDecompose: %d subdomains by %s, weights water %g soil %g wall %g wallFar %g\n",
                settings.numberOfSubdomains, methodName(settings.method).c_str(),
                settings.weights[Role::Water], settings.weights[Role::Soil],
                settings.weights[Role::Wall], settings.weights.wallFar);
    // The earlier folders go only once the first time has been partitioned: a bad case
    // leaves them as they were.
    bool cleared = earlier.empty();
    const auto clearEarlier = [&] {
      if (cleared) return;
      for (const fs::path& dir : earlier) {
        std::printf("  removing %s (-force)\n", dir.string().c_str());
        fs::remove_all(dir);
      }
      cleared = true;
    };
    for (const TimeDirectory& t : times) {
      if (readParticleHeader(t.path / "particles").dimension == 2)
        decompose<2>(c, t, settings, clearEarlier);
      else
        decompose<3>(c, t, settings, clearEarlier);
    }
    std::printf("wrote %s ... %s, %zu time%s\n", processorName(0).c_str(),
                processorName(settings.numberOfSubdomains - 1).c_str(), times.size(),
                times.size() == 1 ? "" : "s");
    return 0;
  });
}
