#include "parallel/ParallelRun.hpp"

#include "core/FormatVec.hpp"
#include "io/ParticleFile.hpp"
#include "parallel/CellOwners.hpp"
#include "parallel/ProcessorCase.hpp"
#include "parallel/RankReductions.hpp"
#include "parallel/WindowOwners.hpp"

#include <algorithm>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>

namespace sph {

template <int Dim>
ParallelRun<Dim>::ParallelRun(const CaseSetup<Dim>& setup, const DecomposeSettings& balance,
                              std::ostream& log)
    : me_(worldRank()), hasSoil_(setup.hasSoil), log_(log), rebalancing_(balance) {
  grid_.setup(setup.domainLo, setup.domainHi, 2.0 * setup.h); // as Simulation's cells
  adopt(windowOwnersOfRun<Dim>(grid_, setup.particles.position, setup.particles.owned));
}

template <int Dim>
void ParallelRun<Dim>::adopt(WindowOwners<Dim>&& map) {
  window_ = std::move(map.window);
  owner_ = std::move(map.owner);
  destinations_ = std::move(map.destinations);
  destinationOwner_ = std::move(map.destinationOwner);
  newMap_ = true;
}

template <int Dim>
void ParallelRun<Dim>::migrate(ParticleSet<Dim>& p, IntegratorState<Dim>& s,
                               std::vector<VecD>* wallAccel, IntegratorType integrator,
                               CellList<Dim>& cells, long step, double time) {
  ScopedPhaseTimer timer(communication_);
  // A particle outside the grid has no cell, hence no owner; one that moved more than a cell
  // since the last sort may have left the window (kWindowRings): every rank stops. One that
  // left its cell of the last sort claims the unowned cells of its new cell's block
  // (CellClaims.hpp), the same reduction telling every rank whether any did.
  std::size_t bad = p.owned;
  bool far = false;
  claims_.clear();
  moved_.clear();
  for (std::size_t i = 0; i < p.owned && bad == p.owned; ++i) {
    if (!cells.inside(p.position[i])) {
      bad = i;
      continue;
    }
    if (!sorted_) continue;
    // Most particles are still in the cell of the last sort (a tank's walls all): one cell
    // index each, the neighbour test only for those that left it.
    const std::uint32_t cell = grid_.globalCellOf(p.position[i]);
    if (cell == key_[i]) continue;
    moved_.push_back(static_cast<std::uint32_t>(i));
    far = !grid_.withinACellOf(p.position[i], key_[i]);
    if (far) {
      bad = i;
      continue;
    }
    const std::uint32_t local = window_.localCell(cell);
    if (local != CellList<Dim>::kNoCell) claims_.collect(window_, owner_, local, me_);
  }
  // Not the hook: this time is counted once. 2: a particle is lost, 1: cells are claimed.
  const int found = sph::largestOverRanks(bad < p.owned ? 2 : claims_.pending() ? 1 : 0);
  if (found == 2) {
    if (bad == p.owned) throw PeerRunError("another rank's particle left the domain");
    throw RunError(
        "particle id " + std::to_string(p.id[bad]) +
        (far ? " moved more than a cell (2h) in one step, to " : " left the domain at ") +
        formatVec<Dim>(p.position[bad]));
  }
  if (key_.size() != p.owned) { // the first sort: the cells the particles start in
    key_.resize(p.owned);
    for (std::size_t i = 0; i < p.owned; ++i)
      key_[i] = grid_.globalCellOf(p.position[i]);
  }
  // A rebalance partitions the cells of the last sort (each one rank's; at the start, before
  // any sort, a restart's cell may be two ranks'), and this migration moves the particles.
  const double start = wallClock();
  BalanceCheck balance;
  if (sorted_ && balanceCheckDue(rebalancing_.settings(), step)) {
    WindowOwners<Dim> map;
    try {
      balance = rebalancing_.check(grid_, cells, key_, p.role, map);
    } catch (const PeerRunError&) {
      throw;
    } catch (const RunError& e) {
      throw RunError("the rebalance at step " + std::to_string(step) + ": " + e.what() +
                     " (without balance { } in system/decomposeParDict the run resumes from its "
                     "last written time)");
    }
    if (balance.rebalanced) adopt(std::move(map));
  }
  // A rebalance's map owns every particle's block already (kOwnerMarginRings + 1).
  if (found == 1 && !balance.rebalanced) {
    const ClaimRound round = claims_.settle(window_, owner_, me_);
    ++claimRounds_;
    claimedCells_ += round.claimed;
    if (round.grew) cells.setWindow(window_.windowFirst(), window_.dims()); // the sort sizes it
  }
  if (newMap_) { // a new map: its destinations the cells the particles lie in
    migration_.migrate(p, s, wallAccel, integrator, destinations_, destinationOwner_, window_, me_,
                       key_);
    newMap_ = false;
    destinations_ = CellList<Dim>();
    std::vector<int>().swap(destinationOwner_);
    cells.setWindow(window_.windowFirst(), window_.dims());
  } else {
    // Owned cells stay owned between maps (claims take unowned ones): only a particle that
    // left its cell of the last sort can leave the rank.
    migration_.migrate(p, s, wallAccel, integrator, window_, owner_, window_, me_, key_,
                       sorted_ ? &moved_ : nullptr);
  }
  migrated_ += migration_.sent();
  if (!balance.rebalanced) return;
  const long moved = sph::sumOverRanks(static_cast<long>(migration_.sent()));
  const int window = sph::largestOverRanks(static_cast<int>(window_.cellCount()));
  const double seconds = wallClock() - start;
  rebalanceSeconds_ += seconds;
  std::ostringstream line;
  line << "Rebalanced at step " << step << ", t = " << std::setprecision(6) << time
       << " s: imbalance " << std::fixed << std::setprecision(3) << balance.before << " -> "
       << balance.after << ", " << moved << " particles migrated, " << std::setprecision(2)
       << 1e3 * seconds << " ms; the largest window " << window << " cells";
  log_ << line.str() << std::endl;
}

template <int Dim>
void ParallelRun<Dim>::buildHalo(ParticleSet<Dim>& p, CellList<Dim>& cells) {
  ScopedPhaseTimer timer(communication_);
  key_.resize(p.owned);
  cells.forEachOccupiedCell([&](std::uint32_t c, std::uint32_t begin, std::uint32_t end) {
    std::fill(key_.begin() + begin, key_.begin() + end, cells.globalCell(c)); // the sort's cells
  });
  sorted_ = true;
  halo_.build(p, cells, owner_, me_);
  haloReceived_ += halo_.received();
}

template <int Dim>
void ParallelRun<Dim>::reduceStep(StepChoice& c) {
  ScopedPhaseTimer timer(communication_);
  leastStepOverRanks(c);
}

template <int Dim>
bool ParallelRun<Dim>::anyRank(bool local) {
  ScopedPhaseTimer timer(communication_);
  return sph::anyRank(local);
}

template <int Dim>
int ParallelRun<Dim>::largestOverRanks(int local) {
  ScopedPhaseTimer timer(communication_);
  return sph::largestOverRanks(local);
}

template <int Dim>
FirstRankSample<Dim> ParallelRun<Dim>::gatherToFirstRank(const ParticleSet<Dim>& p,
                                                         const ParticleSelection<Dim>& selection) {
  ScopedPhaseTimer timer(communication_);
  if (key_.size() != p.owned) { // before the first sort: the cells they start in
    key_.resize(p.owned);
    for (std::size_t i = 0; i < p.owned; ++i)
      key_[i] = grid_.globalCellOf(p.position[i]);
  }
  const ParticleSet<Dim>& read = gather_.gather(p, key_, selection);
  return {read, gather_.caseParticles()};
}

namespace {

/// The log of the ranks other than 0.
class NullBuffer : public std::streambuf {
protected:
  int overflow(int c) override { return c; }
};

/// The log's line of every rank's window: its cells against the grid's, and the bytes they
/// cost the rank (kGridBytesPerCell). Collective.
template <int Dim>
std::string gridWindowsLine(const CellList<Dim>& window) {
  const std::vector<long> cells = gatherFromRanks(static_cast<long>(window.cellCount()));
  const double total = static_cast<double>(window.globalCellCount());
  std::ostringstream line;
  line << std::setprecision(3) << "Grid: ";
  long most = 0;
  for (std::size_t r = 0; r < cells.size(); ++r) {
    line << (r > 0 ? ", " : "") << cells[r];
    if (r == 0) line << " of " << window.globalCellCount() << " cells";
    line << " on rank " << r << " (" << 100.0 * static_cast<double>(cells[r]) / total << " %)";
    most = std::max(most, cells[r]);
  }
  line << "; " << kGridBytesPerCell << " bytes a cell, at most "
       << 1e-6 * static_cast<double>(kGridBytesPerCell * most) << " MB a rank";
  return line.str();
}

template <int Dim>
void runRanks(const CaseDirectory& caseDir, std::ostream& log, const SolveOptions& options) {
  const int me = worldRank(), ranks = worldRanks();
  NullBuffer nothing;
  std::ostream quiet(&nothing);
  std::ostream& out = me == 0 ? log : quiet;

  // Every rank has the in-run functions (the distributed ones run on each, the others on rank 0
  // over a gather); rank 0 alone writes them, into the case's postProcessing/ (not its
  // processor folder's).
  SolveOptions withFunctions = options;
  const auto inCase = [&](const auto& make) {
    return [make, caseDir](const std::string& name, const Dictionary& dict, const CaseDirectory&,
                           double startTime) { return make(name, dict, caseDir, startTime); };
  };
  if (options.functions.make2D) withFunctions.functions.make2D = inCase(options.functions.make2D);
  if (options.functions.make3D) withFunctions.functions.make3D = inCase(options.functions.make3D);

  CaseSetup<Dim> setup;
  agreeOnFailure([&] { setup = readProcessorCase<Dim>(caseDir, me, ranks); });
  agreeOnFailure([&] { resolveProcessorCase<Dim>(setup, caseDir); });
  DecomposeSettings balance;
  agreeOnFailure([&] { balance = readBalanceSettings(caseDir); });
  std::optional<ParallelRun<Dim>> hooks;
  std::optional<Simulation<Dim>> sim;
  agreeOnFailure([&] {
    hooks.emplace(setup, balance, out);
    const std::vector<long> counts = gatherFromRanks(static_cast<long>(setup.particles.owned));
    out << "Parallel: " << ranks << " ranks (processor0 ... processor" << ranks - 1
        << "), particles per rank";
    for (const long n : counts)
      out << ' ' << n;
    out << "; the log below is rank 0's" << std::endl;
    out << gridWindowsLine(hooks->window()) << std::endl;
    sim.emplace(std::move(setup), out, withFunctions, &*hooks);
  });
  const double start = wallClock();
  agreeOnFailure([&] { sim->run(); });
  const double seconds = wallClock() - start;
  const long moved = sumOverRanks(static_cast<long>(hooks->migrated()));
  const long halo = sumOverRanks(static_cast<long>(hooks->haloReceived()));
  const long steps = std::max(1L, sim->stepsDone());
  const double mine = hooks->communicationSeconds(), most = largestOverRanks(mine);
  out << "Parallel: " << moved << " particles migrated between ranks, " << halo / steps
      << " halo copies a step" << std::endl;
  const int window = largestOverRanks(static_cast<int>(hooks->window().cellCount()));
  out << "Parallel: " << hooks->claimRounds() << " claims of unowned cells, "
      << hooks->claimedCells() << " cells claimed; the largest window at the end " << window
      << " cells" << std::endl;
  std::ostringstream line;
  line << std::setprecision(3) << "Parallel: communication (exchanges, migrations, reductions, "
       << "with the waits for slower ranks) " << mine << " s of rank 0's " << seconds << " s ("
       << std::setprecision(2) << 100.0 * mine / std::max(seconds, 1e-12) << " %), at most "
       << std::setprecision(3) << most << " s on a rank";
  out << line.str() << std::endl;
  const Rebalancing<Dim>& rebalancing = hooks->rebalancing();
  std::ostringstream rebalances;
  if (!balance.rebalance)
    rebalances << "Parallel: 0 rebalances (no balance { } in system/decomposeParDict)";
  else
    rebalances << "Parallel: " << rebalancing.rebalances() << " rebalances in "
               << rebalancing.checks() << " checks (every " << balance.balanceInterval
               << " steps, threshold " << balance.balanceThreshold << "), the imbalance found "
               << std::fixed << std::setprecision(3) << rebalancing.meanImbalance()
               << " on average, at most " << rebalancing.largestImbalance() << "; "
               << std::setprecision(1) << 1e3 * hooks->rebalanceSeconds()
               << " ms in the rebalances";
  out << rebalances.str() << std::endl;
}

} // namespace

void runParallelCase(const CaseDirectory& caseDir, std::ostream& log, const SolveOptions& options) {
  int dimension = 0;
  agreeOnFailure([&] {
    dimension =
        readParticleHeader(processorStartFile(caseDir, worldRank(), worldRanks())).dimension;
  });
  if (dimension == 3)
    runRanks<3>(caseDir, log, options);
  else
    runRanks<2>(caseDir, log, options);
}

template class ParallelRun<2>;
template class ParallelRun<3>;

} // namespace sph
