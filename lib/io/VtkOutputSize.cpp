#include "io/VtkOutputSize.hpp"

#include "core/Error.hpp"
#include "core/MemoryBudget.hpp"

#include <algorithm>

namespace sph {

VtkOutputSize vtkOutputSize(const std::vector<ParticleFileInfo>& times) {
  VtkOutputSize s;
  for (const ParticleFileInfo& t : times) {
    s.diskBytes += double(t.count) * vtpBytesPerParticle;
    s.memoryBytes = std::max(s.memoryBytes, double(t.count) * vtkConvertBytesPerParticle);
  }
  return s;
}

void requireVtkOutputFits(const VtkOutputSize& size, const std::filesystem::path& vtkDir,
                          double freeDisk, double availableMemory) {
  if (size.diskBytes > freeDisk)
    throw InputError(vtkDir.string() + ": the selected times make about " +
                     bytesText(size.diskBytes) + " of VTK files before compression; the disk has " +
                     bytesText(freeDisk) +
                     " free: select fewer times (-time, -latestTime) or fields (-fields), or "
                     "free space (or -force to try anyway)");
  const std::string refusal = memoryRefusal("converting the largest time", size.memoryBytes,
                                            availableMemory, "convert on a larger machine");
  if (!refusal.empty()) throw InputError(vtkDir.string() + ": " + refusal);
}

} // namespace sph
