// sphToVTK: the particles of each time as ParaView files, like OpenFOAM's foamToVTK
// (share/docs/sphToVTK.md).
//
// Reads <t>/particles of the selected times; writes VTK/<case>_<n>.vtp, n being the time's
// index among ALL times of the case (so a file keeps its name whatever -time selects), and
// rewrites VTK/<case>.pvd listing every .vtp present for the case's times. A decomposed case
// (-decomposed, or processor folders and no time at the top): VTK/processor<k>/<case>_<n>.vtp
// from processor<k>/<t>/particles, joined per time by VTK/<case>_<n>.pvtp, which the .pvd lists.
#include "core/Error.hpp"
#include "core/MemoryBudget.hpp"
#include "io/CaseDirectory.hpp"
#include "io/CaseParticles.hpp"
#include "io/DecomposedCase.hpp"
#include "io/ParticleFile.hpp"
#include "io/PlainName.hpp"
#include "io/ToolCommandLine.hpp"
#include "io/VtkOutputSize.hpp"
#include "io/VtkWriter.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

using namespace sph;
namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// "(velocity pressure)", "velocity,pressure" or "velocity pressure" -> names.
std::vector<std::string> parseFieldList(const std::string& text) {
  std::vector<std::string> names;
  std::string word;
  for (char c : text + " ") {
    if (c == '(' || c == ')' || c == ',' || c == ' ' || c == '\t' || c == '\n') {
      if (!word.empty()) names.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  const auto available = vtkFieldNames();
  for (const auto& n : names)
    if (n != "position" && std::find(available.begin(), available.end(), n) == available.end()) {
      std::string list;
      for (const auto& a : available)
        list += " " + a;
      throw InputError("-fields: unknown field '" + n + "'; available:" + list);
    }
  if (names.empty()) throw InputError("-fields: no field named in '" + text + "'");
  return names;
}

struct Converted {
  std::size_t particles = 0;
  int dimension = 0;
  double readSeconds = 0, writeSeconds = 0;
};

template <int Dim>
Converted convert(const fs::path& particles, const fs::path& vtp,
                  const std::vector<std::string>& fields, double time) {
  Converted r;
  r.dimension = Dim;
  auto t0 = std::chrono::steady_clock::now();
  const ParticleSet<Dim> p = readParticles<Dim>(particles);
  r.readSeconds = secondsSince(t0);
  r.particles = p.size();
  t0 = std::chrono::steady_clock::now();
  writeVtp(vtp, p, fields, time);
  r.writeSeconds = secondsSince(t0);
  return r;
}

/// Where a case's particles are (CaseParticles) and where their files go.
struct Layout {
  std::string caseName;
  CaseParticles particles;
  std::vector<TimeDirectory> selected;

  bool decomposed() const { return particles.decomposed.has_value(); }
  const std::vector<TimeDirectory>& all() const { return particles.times; }
  std::string stem(std::size_t index) const { return caseName + "_" + std::to_string(index); }
  /// The file of time `index` that the .pvd lists.
  std::string seriesEntry(std::size_t index) const {
    return stem(index) + (decomposed() ? ".pvtp" : ".vtp");
  }
  /// The .vtp of source k of time `index`, relative to VTK/.
  std::string piece(std::size_t index, std::size_t k) const {
    return decomposed() ? processorName(static_cast<int>(k)) + "/" + stem(index) + ".vtp"
                        : stem(index) + ".vtp";
  }
};

Layout layoutOf(const ToolCommandLine& cl, const CaseDirectory& c) {
  Layout l;
  l.caseName = c.name();
  // The case's own times unless asked or unless it has none but processor folders: what a
  // run with -parallel leaves before sphReconstruct.
  l.particles = caseParticles(c, cl.has("decomposed"), std::cout);
  l.selected = l.decomposed() ? cl.selectFrom(l.all()) : cl.selectedTimes();
  return l;
}

} // namespace

int main(int argc, char** argv) {
  return runTool("sphToVTK", [&] {
    ToolCommandLine cl("sphToVTK", "Writes the particles of each time as ParaView files "
                                   "(VTK/<case>_<n>.vtp and the time series VTK/<case>.pvd).");
    cl.addOptions()("force",
                    "convert even when the output seems not to fit on the disk or in memory");
    cl.addOptions()("fields", po::value<std::string>()->value_name("LIST"),
                    "point arrays to write, e.g. '(velocity pressure)' (default: all)");
    cl.addOptions()("decomposed",
                    "convert the processor folders: a .vtp per processor and time, a .pvtp per "
                    "time (the default when the case has no time folder of its own)");
    cl.addTimeOptions();
    if (!cl.parse(argc, argv)) return 0;

    const std::vector<std::string> fields = cl.has("fields")
                                                ? parseFieldList(cl.get<std::string>("fields"))
                                                : std::vector<std::string>{};
    const CaseDirectory c = cl.caseDirectory();
    const Layout layout = layoutOf(cl, c);
    const fs::path vtkDir = c.root() / "VTK";
    if (!cl.has("force")) {
      std::vector<ParticleFileInfo> headers;
      for (const TimeDirectory& t : layout.selected)
        for (const fs::path& f : layout.particles.files(t))
          headers.push_back(readParticleHeader(f));
      requireVtkOutputFits(vtkOutputSize(headers), vtkDir, double(fs::space(c.root()).available),
                           availableMemoryBytes());
    }
    if (!isPlainName(c.name()))
      throw InputError(c.root().string() + ": the case folder's name '" + c.name() + "' " +
                       plainNameProblem(c.name()) +
                       "; it names the files VTK/<case>.pvd and VTK/<case>_<n>.vtp, so it may "
                       "hold only letters, digits and _ - . (rename the folder)");

    // Every converted time, not just this run's, so that a later -latestTime keeps the
    // earlier entries of the series.
    auto writeSeries = [&] {
      std::vector<std::pair<double, std::string>> series;
      for (std::size_t i = 0; i < layout.all().size(); ++i)
        if (fs::exists(vtkDir / layout.seriesEntry(i)))
          series.emplace_back(layout.all()[i].value, layout.seriesEntry(i));
      const fs::path pvd = vtkDir / (c.name() + ".pvd");
      writePvd(pvd, series);
      return std::make_pair(pvd, series.size());
    };

    std::size_t converted = 0;
    try {
      for (const TimeDirectory& t : layout.selected) {
        const auto it = std::find_if(layout.all().begin(), layout.all().end(),
                                     [&](const TimeDirectory& a) { return a.name == t.name; });
        const std::size_t index = static_cast<std::size_t>(it - layout.all().begin());
        const std::vector<fs::path> sources = layout.particles.files(t);
        Converted total;
        std::vector<std::string> pieces;
        for (std::size_t k = 0; k < sources.size(); ++k) {
          pieces.push_back(layout.piece(index, k));
          const fs::path vtp = vtkDir / pieces.back();
          // The header says the dimension; the folder name is the time ParaView shows.
          const Converted r = readParticleHeader(sources[k]).dimension == 2
                                  ? convert<2>(sources[k], vtp, fields, t.value)
                                  : convert<3>(sources[k], vtp, fields, t.value);
          if (k > 0 && r.dimension != total.dimension)
            throw InputError(sources[k].string() + ": " + std::to_string(r.dimension) + "D, but " +
                             sources[0].string() + " is " + std::to_string(total.dimension) + "D");
          total.dimension = r.dimension;
          total.particles += r.particles;
          total.readSeconds += r.readSeconds;
          total.writeSeconds += r.writeSeconds;
        }
        const fs::path entry = vtkDir / layout.seriesEntry(index);
        if (layout.decomposed()) {
          if (total.dimension == 2)
            writePvtp<2>(entry, pieces, fields);
          else
            writePvtp<3>(entry, pieces, fields);
        }
        std::printf("%s: %zu particles (%dD)%s -> %s  (read %.2f s, write %.2f s)\n",
                    t.name.c_str(), total.particles, total.dimension,
                    layout.decomposed()
                        ? (" from " + std::to_string(sources.size()) + " processors").c_str()
                        : "",
                    entry.string().c_str(), total.readSeconds, total.writeSeconds);
        std::fflush(stdout);
        ++converted;
      }
    } catch (...) {
      // The times converted before the bad one still make a usable series; with none
      // converted the existing .pvd stays as it was.
      try {
        if (converted > 0) writeSeries();
      } catch (...) {
      }
      throw;
    }
    const auto [pvd, count] = writeSeries();
    std::printf("wrote %s (%zu times)\n", pvd.string().c_str(), count);
    return 0;
  });
}
