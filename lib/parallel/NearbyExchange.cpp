#include "parallel/NearbyExchange.hpp"

#include "parallel/FieldPacking.hpp"
#include "parallel/RankReductions.hpp"

#include <mpi.h>

#include <limits>

namespace sph {

namespace {

// The fields a kernel sum over a phase reads (probes/Interpolation.hpp), and the id, as members
// of the particle set.
template <int Dim, class F>
void nearbyFields(F&& f) {
  using P = ParticleSet<Dim>;
  f(&P::position);
  f(&P::mass);
  f(&P::density);
  f(&P::material);
  f(&P::role);
  f(&P::id);
}

} // namespace

template <int Dim>
const ParticleSet<Dim>& NearbyExchange<Dim>::collect(const ParticleSet<Dim>& p,
                                                     const ParticleSelection<Dim>& selection,
                                                     double reach) {
  const int ranks = worldRanks(), me = worldRank();
  mine_.clear();
  Vec<Dim> lo = Vec<Dim>::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < p.owned; ++i)
    if (selection.contains(p.position[i], p.material[i])) {
      mine_.push_back(static_cast<std::uint32_t>(i));
      if (!p.position[i].allFinite()) continue; // a kernel sum reads no such particle
      lo = lo.cwiseMin(p.position[i]);
      hi = hi.cwiseMax(p.position[i]);
    }
  boxes_.resize(static_cast<std::size_t>(2 * Dim * ranks));
  double box[2 * Dim];
  for (int d = 0; d < Dim; ++d) {
    box[d] = lo[d];
    box[Dim + d] = hi[d];
  }
  MPI_Allgather(box, 2 * Dim, MPI_DOUBLE, boxes_.data(), 2 * Dim, MPI_DOUBLE, MPI_COMM_WORLD);
  bytes_.exchange([&](int r) {
    if (r == me) return;
    const double* b = boxes_.data() + static_cast<std::size_t>(2 * Dim * r);
    items_.clear();
    for (const std::uint32_t i : mine_) {
      bool near = true;
      for (int d = 0; d < Dim && near; ++d)
        near = p.position[i][d] >= b[d] - reach && p.position[i][d] <= b[Dim + d] + reach;
      if (near) items_.push_back(i);
    }
    nearbyFields<Dim>([&](auto field) { packItems(p.*field, items_, bytes_.send); });
  });
  std::size_t itemBytes = 0;
  nearbyFields<Dim>([&](auto field) { itemBytes += sizeof((p.*field)[0]); });
  const std::size_t received = bytes_.recv.size() / itemBytes, own = mine_.size();
  near_.materialNames = p.materialNames;
  near_.resize(own + received);
  near_.owned = own + received;
  // This rank's own first, in their order, then each source's by rank.
  nearbyFields<Dim>([&](auto field) {
    for (std::size_t k = 0; k < own; ++k)
      (near_.*field)[k] = (p.*field)[mine_[k]];
  });
  const char* from = bytes_.recv.data();
  std::size_t at = own;
  for (int r = 0; r < ranks; ++r) {
    const std::size_t n = bytes_.receivedFrom(r) / itemBytes;
    nearbyFields<Dim>([&](auto field) { from = unpackRange(from, n, at, near_.*field); });
    at += n;
  }
  return near_;
}

template class NearbyExchange<2>;
template class NearbyExchange<3>;

} // namespace sph
