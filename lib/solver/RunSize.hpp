#pragma once
// The memory a run needs, from the start time's particle count, checked before anything is
// allocated: a case too large for the machine is a message with the figure, not a run that
// swaps for hours (share/docs/sphSolve.md, "Size of a run").
#include "io/ParticleFile.hpp"

#include <filesystem>

namespace sph {

/// Peak bytes per particle of sphSolve: particle set, neighbour lists, solver state
/// (peak RSS of a few steps at 5e5 particles, 373 B in 2D, 415 B in 3D, with room for the
/// output buffers: share/docs/sphSolve.md, "Size of a run").
double solveBytesPerParticle(int dim);

/// Throws InputError naming `file` when `info.count` particles need more than `available`
/// bytes; the message says how much and points to -force.
void requireRunFits(const ParticleFileInfo& info, const std::filesystem::path& file,
                    double available);

} // namespace sph
