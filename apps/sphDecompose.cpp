// sphDecompose: splits a case into subdomains for a parallel run, like OpenFOAM's decomposePar
// (share/docs/sphDecompose.md, share/docs/parallel.md).
//
// Reads system/decomposeParDict and the particles of the start time (or -time / -latestTime);
// Zoltan partitions the occupied cells of the solver's neighbour grid, weighted by the cost
// of each kind of particle; writes processor<k>/<t>/particles, one file per subdomain and time.
#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/DecomposedCase.hpp"
#include "io/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "io/ToolCommandLine.hpp"
#include "parallel/CaseGrid.hpp"
#include "parallel/CellPartition.hpp"
#include "parallel/DecomposeSettings.hpp"
#include "parallel/DecompositionSummary.hpp"
#include "parallel/MpiSession.hpp"
#include "parallel/OccupiedCells.hpp"
#include "parallel/SubdomainParticles.hpp"
#include "solver/CaseSetup.hpp"
#include "solver/RunControl.hpp"

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

using namespace sph;
namespace fs = std::filesystem;

namespace {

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
    std::printf("  %-12s %9zu particles (%zu water, %zu soil, %zu wall) in %zu cells, "
                "weight %.1f %%\n",
                processorName(static_cast<int>(k)).c_str(), l.particles(), l.particlesByRole[0],
                l.particlesByRole[1], l.particlesByRole[2], l.cells, 100.0 * s.share(k));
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
  printSummary(summarise(p, ownerOfParticle, ownerOfCell, settings.weights, parts));

  const std::vector<ParticleSet<Dim>> sets = splitByOwner(p, ownerOfParticle, parts);
  beforeFirstWrite();
  for (int k = 0; k < parts; ++k)
    writeParticles(c.root() / processorName(k) / t.name / "particles",
                   sets[static_cast<std::size_t>(k)], info.time, info.step);
  std::fflush(stdout);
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
    cl.addTimeOptions();
    if (!cl.parse(argc, argv)) return 0;

    const CaseDirectory c = cl.caseDirectory();
    const DecomposeSettings settings =
        DecomposeSettings::fromFile(c.systemFile("decomposeParDict"));
    const std::vector<TimeDirectory> times = timesToDecompose(cl, c);
    const std::vector<fs::path> earlier = processorDirectories(c);
    if (!earlier.empty() && !cl.has("force"))
      throw InputError(c.root().string() + " already holds " + earlier.front().filename().string() +
                       (earlier.size() > 1 ? " ... " + earlier.back().filename().string() : "") +
                       " of a decomposition: sphDecompose replaces them only with -force (or "
                       "remove them; sphReconstruct first to keep their results)");

    std::printf("sphDecompose: %d subdomains by %s, weights water %g soil %g wall %g\n",
                settings.numberOfSubdomains, methodName(settings.method).c_str(),
                settings.weights[Role::Water], settings.weights[Role::Soil],
                settings.weights[Role::Wall]);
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
