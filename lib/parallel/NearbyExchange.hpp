#pragma once
// The other ranks' particles that a kernel sum at this rank's particles reads, for a
// distributed in-run function sampled at the current state (RunReduction::withNearby,
// share/docs/parallel.md, "In-run functions"): every rank gives its bounding box of the
// selection's particles to all (an all-gather of 2 Dim doubles), then sends each other rank
// its own particles of the selection within `reach` of that rank's box. Complete whatever the
// particles did since the last cell sort, and before the first: a particle within the reach
// of one of a rank's is within the reach of its box. Buffers kept between samples.
#include "core/ParticleSet.hpp"
#include "parallel/ByteExchange.hpp"
#include "solver/ParticleSelection.hpp"

#include <cstdint>
#include <vector>

namespace sph {

template <int Dim>
class NearbyExchange {
public:
  /// Collective. Returns this rank's owned particles inside `selection`, in their order, then
  /// the other ranks' inside it within `reach` of their box, by rank; own() of them are this
  /// rank's. Only the fields a kernel sum and a phase test read are set: position, mass,
  /// density, material, role and id.
  const ParticleSet<Dim>& collect(const ParticleSet<Dim>& p,
                                  const ParticleSelection<Dim>& selection, double reach);
  std::size_t own() const { return mine_.size(); }
  /// The copies received at the last collect.
  std::size_t received() const { return near_.owned - mine_.size(); }

private:
  ParticleSet<Dim> near_;
  std::vector<std::uint32_t> mine_, items_;
  std::vector<double> boxes_; // per rank lo then hi; lo > hi when it has none
  ByteExchange bytes_;
};

extern template class NearbyExchange<2>;
extern template class NearbyExchange<3>;

} // namespace sph
