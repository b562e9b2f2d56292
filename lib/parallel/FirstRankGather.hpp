#pragma once
// The particles that the in-run functions read, on rank 0, for a parallel run
// (share/docs/parallel.md, "In-run functions"): rank 0's selection (the union of the due
// gathered functions', or a distributed one's own, solver/ParticleSelection.hpp) goes to every
// rank, each sends its owned particles
// inside it, and rank 0 merges them by the cell of the last sort as the migration merges them,
// so that it holds them in the serial run's order (the serial array restricted to the
// selection) and a function's sums add as the serial run's do. Buffers kept between samples.
#include "core/ParticleSet.hpp"
#include "neighbours/Reorder.hpp"
#include "parallel/ByteExchange.hpp"
#include "solver/ParticleSelection.hpp"

#include <cstdint>
#include <vector>

namespace sph {

template <int Dim>
class FirstRankGather {
public:
  /// Collective. key: per owned particle the grid's index of its cell at the last sort;
  /// selection: rank 0's is taken (the others' is ignored). Returns every rank's particles
  /// inside it on rank 0, none on the others. The merge sorts the gathered particles' keys (no
  /// array over the grid's cells).
  const ParticleSet<Dim>& gather(const ParticleSet<Dim>& p, const std::vector<std::uint32_t>& key,
                                 const ParticleSelection<Dim>& selection);
  /// The owned particles of every rank at the last gather (rank 0).
  std::size_t caseParticles() const { return caseParticles_; }

private:
  ParticleSet<Dim> all_;
  ParticleSelection<Dim> selection_; // rank 0's, as every rank received it
  std::vector<char> selectionBytes_;
  std::vector<std::uint32_t> ownedItems_, key_, order_;
  std::vector<std::uint64_t> keyAndPlace_;
  Reorder<Dim> reorder_;
  ByteExchange bytes_;
  std::size_t caseParticles_ = 0;
};

/// A selection as bytes and back, for its broadcast (exact: the bounds' bits are copied).
template <int Dim>
void packSelection(const ParticleSelection<Dim>& s, std::vector<char>& out);
template <int Dim>
void unpackSelection(const std::vector<char>& in, ParticleSelection<Dim>& s);

extern template class FirstRankGather<2>;
extern template class FirstRankGather<3>;

} // namespace sph
