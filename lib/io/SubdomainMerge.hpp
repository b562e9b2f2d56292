#pragma once
// The particles of one time merged from the processor files of a decomposed case (sphReconstruct):
// every particle once, sorted by id, so that the file written from it equals, byte for byte,
// the serial file of the same state sorted by id.
#include "core/ParticleSet.hpp"
#include "io/ParticleFile.hpp"

#include <filesystem>
#include <vector>

namespace sph {

template <int Dim>
struct MergedParticles {
  ParticleSet<Dim> particles;
  double time = 0.0;
  long step = 0;
};

/// Reads every file (the same time of each processor) and merges them. Throws InputError
/// naming the files when they disagree on dimension, time, step or material names, or when
/// a particle id is in two of them.
template <int Dim>
MergedParticles<Dim> mergeSubdomains(const std::vector<std::filesystem::path>& files);

extern template MergedParticles<2> mergeSubdomains<2>(const std::vector<std::filesystem::path>&);
extern template MergedParticles<3> mergeSubdomains<3>(const std::vector<std::filesystem::path>&);

} // namespace sph
