#include "solver/Simulation.hpp"

#include "core/MemoryBudget.hpp"
#include "io/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "solver/RunSize.hpp"

namespace sph {

void runCase(const CaseDirectory& caseDir, std::ostream& log, const SolveOptions& options) {
  const RunControl control =
      RunControl::fromDictionary(Dictionary::fromFile(caseDir.systemFile("controlDict")));
  const std::filesystem::path particles = startTimeDirectory(caseDir, control).path / "particles";
  const ParticleFileInfo info = readParticleHeader(particles);
  const double available = availableMemoryBytes();
  log << "Memory: about " << bytesText(double(info.count) * solveBytesPerParticle(info.dimension))
      << " for " << info.count << " particles, " << bytesText(available) << " available"
      << std::endl;
  if (!options.force) requireRunFits(info, particles, available);
  if (info.dimension == 3) {
    Simulation<3> sim(caseDir, log, options);
    sim.run();
  } else {
    Simulation<2> sim(caseDir, log, options);
    sim.run();
  }
}

} // namespace sph
