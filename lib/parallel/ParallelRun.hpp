#pragma once
// `sphSolve -parallel` (share/docs/parallel.md): one subdomain per MPI rank. ParallelRun is a
// rank's side of the time loop's hooks (solver/ParallelHooks.hpp): the map of cell owners and
// its claims (CellClaims), the migration (ParticleMigration), the rebalancing (Rebalancing),
// the halo (HaloExchange) and the reductions (RankReductions); runParallelCase reads the rank's
// case (ProcessorCase) and runs it.
#include "io/CaseDirectory.hpp"
#include "parallel/CellClaims.hpp"
#include "parallel/FirstRankGather.hpp"
#include "parallel/FunctionReduction.hpp"
#include "parallel/HaloExchange.hpp"
#include "parallel/ParticleMigration.hpp"
#include "parallel/Rebalancing.hpp"
#include "parallel/WindowOwners.hpp"
#include "solver/CaseSetup.hpp"
#include "solver/ParallelHooks.hpp"
#include "solver/PhaseTimes.hpp"
#include "solver/Simulation.hpp"

#include <cstdint>
#include <iosfwd>
#include <vector>

namespace sph {

/// The bytes a cell of a rank's window costs it: the cell starts of the sort, the halo's
/// (neighbours/CellList.hpp), the owners (CellOwners.hpp) and the migration's merge counts
/// (ParticleMigration.hpp), 4 each, and the cell list's flag of the blocks holding halo, 1.
constexpr long kGridBytesPerCell = 17;

template <int Dim>
class ParallelRun final : public ParallelHooks<Dim> {
public:
  using VecD = Vec<Dim>;

  /// The cell owners of the setup's grid (collective). balance: decomposeParDict's settings
  /// (rebalancing on when it has balance { }); log: where a rebalance is reported (rank 0's).
  ParallelRun(const CaseSetup<Dim>& setup, const DecomposeSettings& balance, std::ostream& log);

  void migrate(ParticleSet<Dim>& p, IntegratorState<Dim>& s, std::vector<VecD>* wallAccel,
               IntegratorType integrator, CellList<Dim>& cells, long step, double time) override;
  void buildHalo(ParticleSet<Dim>& p, CellList<Dim>& cells) override;
  void refreshHalo(ParticleSet<Dim>& p) override {
    ScopedPhaseTimer timer(communication_);
    halo_.refresh(p, hasSoil_);
  }
  void refreshWalls(ParticleSet<Dim>& p, const WallIndex& walls,
                    std::vector<VecD>& wallViscousVelocity, std::vector<VecD>& bedNormal) override {
    ScopedPhaseTimer timer(communication_);
    halo_.refreshWalls(p, walls, wallViscousVelocity, bedNormal);
  }
  void refreshWaterAtSoil(WaterAtSoil& waterAtSoil, const SoilIndex& soil) override {
    ScopedPhaseTimer timer(communication_);
    halo_.refreshWaterAtSoil(waterAtSoil, soil);
  }
  void refreshPorosity(ParticleSet<Dim>& p, std::vector<double>& porosity) override {
    ScopedPhaseTimer timer(communication_);
    halo_.refreshPorosity(p, porosity);
  }
  void reduceStep(StepChoice& c) override;
  bool anyRank(bool local) override;
  int largestOverRanks(int local) override;
  FirstRankSample<Dim> gatherToFirstRank(const ParticleSet<Dim>& p,
                                         const ParticleSelection<Dim>& selection) override;
  RunReduction<Dim>& functionReduction() override { return functionReduction_; }

  /// This rank's window of the grid (CellOwners' rankWindows) and the owners of its cells.
  const CellList<Dim>& window() const { return window_; }
  const std::vector<int>& cellOwners() const { return owner_; }
  /// This rank's particles sent away by the migrations, and halo copies received, so far.
  std::size_t migrated() const { return migrated_; }
  std::size_t haloReceived() const { return haloReceived_; }
  /// The migrations that claimed unowned cells (CellClaims) so far, and the cells they claimed
  /// over all ranks.
  long claimRounds() const { return claimRounds_; }
  std::size_t claimedCells() const { return claimedCells_; }
  /// Wall seconds in this rank's hooks so far: the exchanges, migrations and reductions, the
  /// in-run functions' among them (FunctionReduction), with the waits for slower ranks that
  /// they include.
  double communicationSeconds() const { return communication_ + functionReduction_.seconds(); }
  const HaloExchange<Dim>& halo() const { return halo_; }
  const Rebalancing<Dim>& rebalancing() const { return rebalancing_; }
  /// Wall seconds of the rebalances so far: the checks that repartitioned and their migrations.
  double rebalanceSeconds() const { return rebalanceSeconds_; }

private:
  int me_ = 0;
  bool hasSoil_ = false; // the case has soil: the halo carries the stresses too
  /// Takes the window of a map of every cell (built at the start and at a rebalance): the next
  /// migration finds its destinations in the whole map, then Simulation's cells take the window.
  void adopt(WindowOwners<Dim>&& map);

  CellList<Dim>
      grid_; // the run's grid, whole (Simulation's cells before their window); never built
  CellList<Dim> window_;   // this rank's window of it: Simulation's cells from the first migration
  std::vector<int> owner_; // per cell of window_
  // From a new map to the migration after it: the cells this rank's particles lie in, their owners.
  CellList<Dim> destinations_;
  std::vector<int> destinationOwner_;
  bool newMap_ = false;
  std::vector<std::uint32_t>
      key_;             // per owned particle: the grid's index of its cell at the last sort
  bool sorted_ = false; // key_ is the last sort's (not the start's cells)
  std::vector<std::uint32_t> moved_; // the owned particles out of their cell of the last sort
  std::ostream& log_;
  Rebalancing<Dim> rebalancing_;
  double rebalanceSeconds_ = 0.0;
  ParticleMigration<Dim> migration_;
  CellClaims<Dim> claims_;
  long claimRounds_ = 0;
  std::size_t claimedCells_ = 0;
  HaloExchange<Dim> halo_;
  FirstRankGather<Dim> gather_;
  FunctionReduction<Dim> functionReduction_{*this};
  std::size_t migrated_ = 0, haloReceived_ = 0;
  double communication_ = 0.0;
};

/// Runs the case on the ranks of MPI_COMM_WORLD (MPI started: MpiSession): rank r reads
/// processor<r>, writes processor<r>/<t>/particles; rank 0 alone writes the log to `log`.
/// An error on any rank ends every rank, the message printed once (RankReductions.hpp).
void runParallelCase(const CaseDirectory& caseDir, std::ostream& log, const SolveOptions& options);

extern template class ParallelRun<2>;
extern template class ParallelRun<3>;

} // namespace sph
