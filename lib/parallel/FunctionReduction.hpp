#pragma once
// The in-run functions' reduction over the ranks of a parallel run (solver/RunFunction.hpp's
// RunReduction, share/docs/parallel.md, "In-run functions"): sums of integers and maxima over
// MPI_COMM_WORLD, exact in any order, gathers to rank 0 through the run's hooks (the merge by
// the last sort's cells of parallel/FirstRankGather) and the particles near each rank's
// (parallel/NearbyExchange), counted for the log, with the time they take.
#include "parallel/NearbyExchange.hpp"
#include "solver/ParallelHooks.hpp"

namespace sph {

template <int Dim>
class FunctionReduction final : public RunReduction<Dim> {
public:
  explicit FunctionReduction(ParallelHooks<Dim>& hooks) : hooks_(hooks) {}

  bool writes() const override;
  void sum(std::vector<std::int64_t>& values) override;
  void largest(std::vector<double>& values) override;
  const ParticleSet<Dim>& gather(const ParticleSet<Dim>& owned,
                                 const ParticleSelection<Dim>& selection) override;
  NearbyParticles<Dim> withNearby(const ParticleSet<Dim>& owned,
                                  const ParticleSelection<Dim>& selection, double reach) override;
  std::pair<std::size_t, std::size_t> takeGathered(std::size_t owned) override;
  std::size_t takeNearby() override;

  /// Wall seconds in the reductions and the nearby exchanges so far (the gathers are the
  /// hooks' own, counted there), the waits for slower ranks included.
  double seconds() const { return seconds_; }

private:
  ParallelHooks<Dim>& hooks_;
  NearbyExchange<Dim> nearby_;
  std::size_t gathered_ = 0, nearbyReceived_ = 0;
  double seconds_ = 0.0;
};

extern template class FunctionReduction<2>;
extern template class FunctionReduction<3>;

} // namespace sph
