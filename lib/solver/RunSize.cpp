#include "solver/RunSize.hpp"

#include "core/Error.hpp"
#include "core/MemoryBudget.hpp"

namespace sph {

double solveBytesPerParticle(int dim) {
  return dim == 2 ? 500 : 600;
}

void requireRunFits(const ParticleFileInfo& info, const std::filesystem::path& file,
                    double available) {
  const std::string refusal = memoryRefusal(
      std::to_string(info.count) + " particles (" + std::to_string(info.dimension) + "D)",
      double(info.count) * solveBytesPerParticle(info.dimension), available,
      "generate the case with a larger dp");
  if (!refusal.empty()) throw InputError(file.string() + ": " + refusal);
}

} // namespace sph
