#include "parallel/FunctionReduction.hpp"

#include "parallel/RankReductions.hpp"
#include "solver/PhaseTimes.hpp"

#include <mpi.h>

namespace sph {

template <int Dim>
bool FunctionReduction<Dim>::writes() const {
  return worldRank() == 0;
}

template <int Dim>
void FunctionReduction<Dim>::sum(std::vector<std::int64_t>& values) {
  if (values.empty()) return;
  ScopedPhaseTimer timer(seconds_);
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_INT64_T, MPI_SUM,
                MPI_COMM_WORLD);
}

template <int Dim>
void FunctionReduction<Dim>::largest(std::vector<double>& values) {
  if (values.empty()) return;
  ScopedPhaseTimer timer(seconds_);
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_MAX,
                MPI_COMM_WORLD);
}

template <int Dim>
const ParticleSet<Dim>& FunctionReduction<Dim>::gather(const ParticleSet<Dim>& owned,
                                                       const ParticleSelection<Dim>& selection) {
  const FirstRankSample<Dim> sample = hooks_.gatherToFirstRank(owned, selection);
  gathered_ += sample.particles.owned;
  return sample.particles;
}

template <int Dim>
NearbyParticles<Dim> FunctionReduction<Dim>::withNearby(const ParticleSet<Dim>& owned,
                                                        const ParticleSelection<Dim>& selection,
                                                        double reach) {
  ScopedPhaseTimer timer(seconds_);
  const ParticleSet<Dim>& near = nearby_.collect(owned, selection, reach);
  nearbyReceived_ += nearby_.received();
  return {near, nearby_.own()};
}

template <int Dim>
std::pair<std::size_t, std::size_t> FunctionReduction<Dim>::takeGathered(std::size_t owned) {
  ScopedPhaseTimer timer(seconds_);
  const std::size_t taken = gathered_;
  gathered_ = 0;
  return {taken, static_cast<std::size_t>(sumOverRanks(static_cast<long>(owned)))};
}

template <int Dim>
std::size_t FunctionReduction<Dim>::takeNearby() {
  ScopedPhaseTimer timer(seconds_);
  const long taken = sumOverRanks(static_cast<long>(nearbyReceived_));
  nearbyReceived_ = 0;
  return static_cast<std::size_t>(taken);
}

template class FunctionReduction<2>;
template class FunctionReduction<3>;

} // namespace sph
