// sphReconstruct: merges the processor folders of a decomposed case back into the case's own
// time folders, like OpenFOAM's reconstructPar (share/docs/sphReconstruct.md).
//
// For each selected time held by every processor<k>/<t>/particles, writes <t>/particles with
// every particle once, sorted by id: the same bytes as the serial file sorted by id.
#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/DecomposedCase.hpp"
#include "io/ParticleFile.hpp"
#include "io/SubdomainMerge.hpp"
#include "io/ToolCommandLine.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

using namespace sph;
namespace fs = std::filesystem;

namespace {

template <int Dim>
std::size_t reconstruct(const std::vector<fs::path>& files, const fs::path& target) {
  const MergedParticles<Dim> m = mergeSubdomains<Dim>(files);
  writeParticles(target, m.particles, m.time, m.step);
  return m.particles.size();
}

} // namespace

int main(int argc, char** argv) {
  return runTool("sphReconstruct", [&] {
    ToolCommandLine cl("sphReconstruct",
                       "Merges the processor folders of a decomposed case into its time folders "
                       "(processor<k>/<t>/particles -> <t>/particles).");
    cl.addOptions()("newTimes", "only the times the case does not hold yet");
    cl.addOptions()("force", "replace the particles of times the case already holds");
    cl.addTimeOptions();
    if (!cl.parse(argc, argv)) return 0;
    if (cl.has("newTimes") && cl.has("force"))
      throw InputError("-newTimes and -force exclude each other (see 'sphReconstruct -help')");

    const CaseDirectory c = cl.caseDirectory();
    const DecomposedCase d = readableDecomposedCase(c, std::cout);
    const std::vector<TimeDirectory> selected = cl.selectFrom(d.times);

    // Every refusal before the first write: a case is changed whole or not at all.
    std::vector<TimeDirectory> times;
    for (const TimeDirectory& t : selected) {
      const fs::path target = c.root() / t.name / "particles";
      if (fs::exists(target) && cl.has("newTimes")) continue;
      if (fs::exists(target) && !cl.has("force"))
        throw InputError(target.string() +
                         " exists: give -newTimes to reconstruct only the times the case does "
                         "not hold, or -force to replace it");
      times.push_back(t);
    }

    for (const TimeDirectory& t : times) {
      std::vector<fs::path> files;
      for (std::size_t k = 0; k < d.processors.size(); ++k)
        files.push_back(d.particles(k, t));
      const fs::path target = c.root() / t.name / "particles";
      const std::size_t n = readParticleHeader(files[0]).dimension == 2
                                ? reconstruct<2>(files, target)
                                : reconstruct<3>(files, target);
      std::printf("%s: %zu particles from %zu processors -> %s\n", t.name.c_str(), n, files.size(),
                  target.string().c_str());
      std::fflush(stdout);
    }
    std::printf("reconstructed %zu time%s\n", times.size(), times.size() == 1 ? "" : "s");
    return 0;
  });
}
