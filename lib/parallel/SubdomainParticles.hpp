#pragma once
// The particles of each subdomain: a case's particle set split by the owner of each particle's
// cell, every field with it, in the original order, the material names kept whole (so a
// particle's material id means the same in every processor file).
#include "core/ParticleSet.hpp"

#include <vector>

namespace sph {

/// owner[i] in [0, parts) for each particle i of [0, p.owned).
template <int Dim>
std::vector<ParticleSet<Dim>> splitByOwner(const ParticleSet<Dim>& p, const std::vector<int>& owner,
                                           int parts);

extern template std::vector<ParticleSet<2>> splitByOwner<2>(const ParticleSet<2>&,
                                                            const std::vector<int>&, int);
extern template std::vector<ParticleSet<3>> splitByOwner<3>(const ParticleSet<3>&,
                                                            const std::vector<int>&, int);

} // namespace sph
