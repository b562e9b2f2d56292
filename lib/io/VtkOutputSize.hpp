#pragma once
// The size of what sphToVTK writes, from the particle files' headers, checked before the
// first file: output that does not fit on the disk, or a time that does not fit in memory,
// is a message with the figure (share/docs/sphToVTK.md, "Size of the output").
#include "io/ParticleFile.hpp"

#include <filesystem>
#include <vector>

namespace sph {

struct VtkOutputSize {
  double diskBytes = 0;   // all .vtp files, uncompressed (zlib makes them smaller)
  double memoryBytes = 0; // the largest time: particle set and VTK arrays
};

/// Uncompressed bytes of a .vtp per particle with every field (points, vertex cells,
/// velocity, scalars, 9-component stress, material, role, id): an upper bound, zlib makes a
/// written file 10 to 15 times smaller (13 B per particle for damBreak2D at time 0).
constexpr double vtpBytesPerParticle = 200;
/// Peak memory per particle while one time is converted: 305 B measured in 2D, 274 B in 3D
/// at 5e5 particles (share/docs/sphToVTK.md, "Size of the output").
constexpr double vtkConvertBytesPerParticle = 400;

VtkOutputSize vtkOutputSize(const std::vector<ParticleFileInfo>& times);

/// Throws InputError (naming `vtkDir` or the case) when the output exceeds `freeDisk` or a
/// time exceeds `availableMemory`.
void requireVtkOutputFits(const VtkOutputSize& size, const std::filesystem::path& vtkDir,
                          double freeDisk, double availableMemory);

} // namespace sph
