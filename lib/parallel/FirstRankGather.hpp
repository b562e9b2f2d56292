#pragma once
// The whole case's particles on rank 0, for the in-run functions of a parallel run
// (share/docs/parallel.md): every rank's owned particles gathered, then merged by the cell of
// the last sort as the migration merges them, so that rank 0 holds them in the serial run's
// order and a function's sums add as the serial run's do. Buffers kept between samples.
#include "core/ParticleSet.hpp"
#include "neighbours/Reorder.hpp"
#include "parallel/ByteExchange.hpp"

#include <cstdint>
#include <vector>

namespace sph {

template <int Dim>
class FirstRankGather {
public:
  /// Collective. key: per owned particle its cell at the last sort, in [0, keyCount). Returns
  /// every rank's particles on rank 0, none on the others.
  const ParticleSet<Dim>& gather(const ParticleSet<Dim>& p, const std::vector<std::uint32_t>& key,
                                 std::size_t keyCount);

private:
  ParticleSet<Dim> all_;
  std::vector<std::uint32_t> ownedItems_, key_, count_, order_;
  Reorder<Dim> reorder_;
  ByteExchange bytes_;
};

extern template class FirstRankGather<2>;
extern template class FirstRankGather<3>;

} // namespace sph
