#include "solver/Simulation.hpp"

#include "core/FormatVec.hpp"
#include "core/MemoryBudget.hpp"
#include "io/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "io/PlainName.hpp"
#include "solver/CarriedFields.hpp"
#include "solver/RunSize.hpp"
#include "solver/StopRequest.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace sph {

template <int Dim>
Simulation<Dim>::Simulation(const CaseDirectory& caseDir, std::ostream& log, SolveOptions options)
    : Simulation(readCase<Dim>(caseDir), log, std::move(options)) {}

template <int Dim>
Simulation<Dim>::Simulation(CaseSetup<Dim> setup, std::ostream& log, SolveOptions options,
                            ParallelHooks<Dim>* parallel)
    : setup_(std::move(setup)), options_(std::move(options)), parallel_(parallel),
      log_(log, setup_.control.logInterval), p_(std::move(setup_.particles)),
      rates_(setup_, options_.soilDamping) {
  setup_.particles = ParticleSet<Dim>();
  time_ = setup_.time;
  step_ = setup_.step;
  cells_.setup(setup_.domainLo, setup_.domainHi, 2.0 * setup_.h);
  rates_.setHalo(parallel_);

  // In-run functions (probes).
  if (setup_.functions) {
    const Dictionary& fd = *setup_.functions;
    const MakeRunFunction<Dim>& make = options_.functions.template make<Dim>();
    for (const std::string& name : fd.keys()) {
      if (!fd.isDict(name)) fd.error(name, "expected a function sub-dictionary { type ...; }");
      requirePlainKey(fd, name, "function");
      if (!make)
        fd.error(name, "this program runs no in-run functions (it gives the solver no "
                       "RunFunctionFactory; sphSolve does)");
      if (!setup_.caseDir)
        fd.error(name, "in-run functions write into the case directory, and this run has none");
      functions_.push_back(make(name, fd.subDict(name), *setup_.caseDir, time_));
    }
    fd.checkUnknownKeys(); // a misspelt key of a function
    nextSample_.assign(functions_.size(), time_);
    due_.assign(functions_.size(), 0);
  }
  materials_.names = p_.materialNames;
  for (std::size_t m = 0; m < p_.materialNames.size() && m < setup_.phases.size(); ++m)
    materials_.roles.push_back(setup_.phases[m].role);

  const std::size_t n = p_.size();
  if (setup_.control.soilSubCycling && setup_.soilAndWater) subCycling_.emplace();
  if (setup_.hasSoil) state_.soilList.build(p_.role, p_.owned);
  rates_.collectWalls(p_);
  state_.resize(n, setup_.hasSoil, setup_.porous, subCycling_.has_value());
  wallAccel_.assign(setup_.movingWalls ? n : 0, VecD::Zero());
  if (parallel_) {
    // The first halo build grows every per-particle array past the owned count: the room taken
    // here (a halo up to the owned count; pages not written cost no memory) keeps that copy of
    // every array and its page faults out of the time loop.
    const std::size_t room = 2 * n;
    p_.forEachField([&](const char*, auto& field) { field.reserve(room); });
    state_.reserve(room);
    if (setup_.movingWalls) wallAccel_.reserve(room);
  }
  order_.reserve(n);
  const double interval = setup_.control.writeInterval;
  nextWrite_ = (std::floor(time_ / interval + 1e-9) + 1.0) * interval;
  // Walls take the velocity of their motion at the start time.
  if (setup_.movingWalls) movingWalls_.collect(p_, setup_.phases, setup_.patches);
  moveWalls(time_, time_);
}

template <int Dim>
Simulation<Dim>::~Simulation() = default;

template <int Dim>
void Simulation<Dim>::sortByCell() {
  std::vector<VecD>* wallAccel = setup_.movingWalls ? &wallAccel_ : nullptr;
  if (parallel_)
    parallel_->migrate(p_, state_, wallAccel, setup_.control.integrator, cells_, step_, time_);
  const std::size_t n = p_.owned;
  const std::size_t bad = cells_.build(p_.position, n, order_);
  if (bad != n)
    throw RunError("particle id " + std::to_string(p_.id[bad]) + " left the domain at " +
                   formatVec<Dim>(p_.position[bad]));
  ScopedPhaseTimer timer(times_.reorder);
  forEachCarriedField<Dim>(
      p_, state_, wallAccel, setup_.control.integrator,
      [&](const char*, auto& field) { reorder_.permute(field, order_); }, true);
  if (setup_.hasSoil) {
    // The soil's arrays follow their particles: the ranks of the list before the sort, in the
    // particles' new order; then the list of the new order.
    state_.soilList.orderAfterMove(order_, p_.role, soilOrder_);
    forEachSoilCarriedField<Dim>(state_, setup_.control.integrator, [&](const char*, auto& field) {
      soilReorder_.permute(field, soilOrder_);
    });
    state_.soilList.build(p_.role, n);
  }
  // The soil's state moves through scratch of the soil's size; without soil it is cleared
  // (zero but at the walls, whose stress the wall pass writes).
  forEachSoilStateField<Dim>(p_, [&](const char*, auto& field, const auto& zero) {
    if (setup_.hasSoil)
      soilReorder_.permuteSoilEntries(field, order_, state_.soilList, zero);
    else
      std::fill_n(field.begin(), n, zero);
  });
  if (setup_.movingWalls) movingWalls_.collect(p_, setup_.phases, setup_.patches);
  if (parallel_) {
    parallel_->buildHalo(p_, cells_);
    if (setup_.hasSoil) state_.soilList.build(p_.role, n); // with the halo's soil
    // The passes index the work arrays by neighbour too: sized to owned and halo.
    state_.resize(p_.size(), setup_.hasSoil, setup_.porous, subCycling_.has_value());
    if (setup_.movingWalls) wallAccel_.resize(p_.size(), VecD::Zero());
  }
  rates_.collectWalls(p_); // with the halo's walls, if any
  if (subCycling_)
    subCycling_->collect(p_, cells_, state_.soilList); // with the halo's soil, if any
}

template <int Dim>
void Simulation<Dim>::moveWalls(double t0, double t1) {
  if (setup_.movingWalls) movingWalls_.move(p_, wallAccel_, setup_.phases, setup_.patches, t0, t1);
}

template <int Dim>
StepChoice Simulation<Dim>::chooseStep(const EvaluationStats& stats) const {
  const RunControl& control = setup_.control;
  const auto criteria = [&](const RateStats& r) {
    return chooseTimeStep(setup_.h, control.CFL, r.maxSignal, r.maxAccel, setup_.maxNu,
                          control.maxDeltaT, r.maxDragRate);
  };
  // Sub-cycled, the step is the water's and the soil takes its own within it.
  StepChoice c = criteria(subCycling_ ? stats.water : stats.all);
  if (parallel_) parallel_->reduceStep(c); // every rank takes the same step
  StepChoice soil = subCycling_ ? criteria(stats.soil) : c;
  if (parallel_ && subCycling_) parallel_->reduceStep(soil); // and the same soil sub-steps
  if (subCycling_ && kMaxSoilSubSteps * soil.dt < c.dt) {
    c.dt = c.allowed = kMaxSoilSubSteps * soil.dt;
    c.limit = soil.limit;
  }
  // Land exactly on the next write time and on endTime; split the last two steps evenly
  // so that no tiny step is left over.
  const double target = std::min(nextWrite_, control.endTime);
  const double left = target - time_;
  if (left <= c.dt * (1.0 + 1e-9)) {
    c.dt = left;
    c.landing = true;
  } else if (left < 2.0 * c.dt) {
    c.dt = 0.5 * left; // the next step lands
  }
  if (subCycling_ && soil.dt < c.dt)
    c.soilSubSteps = static_cast<int>(std::ceil(c.dt / soil.dt * (1.0 - 1e-9)));
  return c;
}

template <int Dim>
void Simulation<Dim>::checkState(double dt, double allowed) {
  // The first particle (lowest index) with a non-finite field or outside the domain.
  const std::size_t n = p_.owned;
  std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = p_.position[i].allFinite() && p_.velocity[i].allFinite() &&
                        std::isfinite(p_.density[i]) && std::isfinite(p_.pressure[i]);
    if (!finite || !cells_.inside(p_.position[i])) bad = std::min(bad, i);
  }
  const bool collapse = allowed < setup_.control.minDeltaT; // a landing step may be short by design
  const bool failed = parallel_ ? parallel_->anyRank(bad < n) : bad < n;
  if (!failed && !collapse) return;

  std::ostringstream what;
  if (bad < n) {
    const std::size_t i = bad;
    std::string field = "position";
    if (!p_.position[i].allFinite())
      field = "position is not finite";
    else if (!p_.velocity[i].allFinite())
      field = "velocity is not finite";
    else if (!std::isfinite(p_.density[i]))
      field = "density is not finite";
    else if (!std::isfinite(p_.pressure[i]))
      field = "pressure is not finite";
    else
      field =
          "it left the domain " + formatVec<Dim>(cells_.lo()) + " - " + formatVec<Dim>(cells_.hi());
    what << "particle id " << p_.id[i] << " (" << roleName(p_.role[i]) << ", material '"
         << p_.materialNames[p_.material[i]] << "') at " << formatVec<Dim>(p_.position[i]) << ": "
         << field;
  } else if (!collapse) {
    what << "another rank's particle failed the state check (its message says which)";
  } else {
    what << "the time step collapsed to " << allowed << " s (" << stepLimitName(lastLimit_)
         << " limit), below minDeltaT " << setup_.control.minDeltaT << " s";
  }
  what << ", in step " << step_ + 1 << " from t = " << std::setprecision(9) << time_ << " s";

  // Put back the last good state (the start of this step) and keep it on disk.
  symplecticRestore(p_, state_, setup_.phases);
  moveWalls(time_ + dt, time_);
  if (options_.writeResults) {
    write();
    what << "; the last good state (t = " << time_ << " s) is in "
         << outputDir().timePath(time_).string();
  }
  if (bad == n && !collapse) throw PeerRunError(what.str());
  throw RunError(what.str());
}

template <int Dim>
const CaseDirectory& Simulation<Dim>::outputDir() const {
  if (!setup_.caseDir) throw RunError("this run has no case directory to write into");
  return *setup_.caseDir;
}

template <int Dim>
void Simulation<Dim>::write() {
  ScopedPhaseTimer timer(times_.output);
  const auto path = outputDir().timePath(time_) / "particles";
  if (!parallel_) {
    writeParticles<Dim>(path, p_, time_, step_);
    lastWritten_ = time_;
    return;
  }
  // A rank that cannot write (a full disk) stops every rank here, where all of them are,
  // instead of leaving the others in the next step's exchanges.
  std::string error;
  try {
    writeParticles<Dim>(path, p_, time_, step_);
  } catch (const std::exception& e) {
    error = e.what();
  }
  if (parallel_->anyRank(!error.empty())) {
    if (!error.empty()) throw RunError(error);
    throw PeerRunError("another rank could not write " + CaseDirectory::timeName(time_));
  }
  lastWritten_ = time_;
}

template <int Dim>
EvaluationStats Simulation<Dim>::evaluate(double t) {
  if (parallel_) parallel_->refreshHalo(p_);
  const EvaluationStats stats = rates_(t, p_, cells_, wallAccel_, state_, times_);
  interactions_ += stats.all.interactions;
  return stats;
}

template <int Dim>
StepChoice Simulation<Dim>::advanceSymplectic() {
  const double t = time_;
  lastStats_ = evaluate(t);
  const StepChoice choice = chooseStep(lastStats_);
  const double dt = choice.dt;
  {
    ScopedPhaseTimer timer(times_.integration);
    symplecticPredict(p_, state_, setup_.phases, dt);
  }
  moveWalls(t, t + 0.5 * dt);
  evaluate(t + 0.5 * dt);
  {
    ScopedPhaseTimer timer(times_.integration);
    symplecticCorrect(p_, state_, setup_.phases, dt);
  }
  moveWalls(t + 0.5 * dt, t + dt);
  return choice;
}

template <int Dim>
StepChoice Simulation<Dim>::advanceLeapfrog() {
  const double t = time_;
  if (!ratesValid_) {
    lastStats_ = evaluate(t);
    ratesValid_ = true;
  }
  const StepChoice choice = chooseStep(lastStats_);
  const double dt = choice.dt;
  const int n = choice.soilSubSteps;
  {
    ScopedPhaseTimer timer(times_.integration);
    leapfrogKickDrift(p_, state_, setup_.phases, dt, n > 1);
  }
  if (n > 1)
    subCycleSoil(t, dt, n);
  else
    moveWalls(t, t + dt);
  lastStats_ = evaluate(t + dt);
  {
    ScopedPhaseTimer timer(times_.integration);
    leapfrogKick(p_, state_, setup_.phases, dt, n > 1);
    if (n > 1) soilSubKick(p_, state_, *subCycling_, setup_.phases, dt / n, n - 1.0);
  }
  // The rates just evaluated saw the predicted velocity and density, not the closing kick's;
  // a run resumed from this write evaluates them from the written state. So does the run
  // going on, one evaluation a write, and a resume is exact.
  if (choice.landing) ratesValid_ = false;
  return choice;
}

template <int Dim>
void Simulation<Dim>::subCycleSoil(double t, double dt, int n) {
  SoilSubCycling<Dim>& sub = *subCycling_;
  sub.hold(state_);
  const double delta = dt / n;
  for (int k = 0; k < n; ++k) {
    {
      ScopedPhaseTimer timer(times_.integration);
      soilSubKickDrift(p_, state_, sub, setup_.phases, delta);
    }
    const double t1 = k + 1 == n ? t + dt : t + (k + 1) * delta;
    moveWalls(t + k * delta, t1);
    if (k + 1 == n) return; // the step's end: the full evaluation and the closing kicks
    if (parallel_) parallel_->refreshHalo(p_);
    interactions_ +=
        rates_.soilSubStep(t1, p_, cells_, wallAccel_, state_, sub, times_).interactions;
    ScopedPhaseTimer timer(times_.integration);
    soilSubKick(p_, state_, sub, setup_.phases, delta, 0.0);
  }
}

template <int Dim>
void Simulation<Dim>::advance() {
  {
    ScopedPhaseTimer timer(times_.neighbours);
    sortByCell();
  }
  const StepChoice choice = setup_.control.integrator == IntegratorType::Symplectic
                                ? advanceSymplectic()
                                : advanceLeapfrog();
  lastAllowedDt_ = choice.allowed;
  lastLimit_ = choice.limit;
  lastSoilSubSteps_ = choice.soilSubSteps;
  checkState(choice.dt, choice.allowed);

  // Landing, the time is set to the write time itself (no round-off drift of the schedule);
  // otherwise it moves by the step the particles took.
  const RunControl& control = setup_.control;
  time_ = choice.landing ? std::min(nextWrite_, control.endTime) : time_ + choice.dt;
  ++step_;
  ++stepsDone_;
  // The write schedule moves on here, so that a caller stepping by advance() alone passes
  // the write times too.
  writeDue_ = time_ >= nextWrite_ - 1e-12 * std::max(1.0, control.endTime);
  if (writeDue_)
    nextWrite_ = (std::floor(time_ / control.writeInterval + 1e-6) + 1.0) * control.writeInterval;
}

template <int Dim>
void Simulation<Dim>::sampleFunctions() {
  // Runs that write nothing (sphBenchmark, sphSafetyFactor's trials) do not sample the in-run
  // functions either: their files would replace the series of the case's real run.
  if (!options_.writeResults) return;
  ScopedPhaseTimer timer(times_.functions);
  // Every rank has the functions and the same time, so the same ones are due on every rank.
  bool any = false, anyGathered = false;
  for (std::size_t k = 0; k < functions_.size(); ++k) {
    due_[k] = time_ + 1e-12 >= nextSample_[k];
    any = any || due_[k];
    anyGathered = anyGathered || (due_[k] && !functions_[k]->distributed());
  }
  if (!any) return;
  const auto viewOf = [&](const ParticleSet<Dim>& particles) {
    return RunView<Dim>{particles,
                        time_,
                        step_,
                        setup_.h,
                        static_cast<int>(setup_.control.kernel),
                        setup_.dp,
                        &materials_,
                        parallel_ ? &parallel_->functionReduction() : nullptr};
  };
  const RunView<Dim> owned = viewOf(p_);
  RunReduction<Dim>& reduction = owned.reduction();
  // The distributed functions first, each over this rank's owned particles: a gather of theirs
  // takes the buffer that the gather below fills.
  for (std::size_t k = 0; k < functions_.size(); ++k)
    if (due_[k] && functions_[k]->distributed()) functions_[k]->execute(owned);
  if (anyGathered) {
    // The others on rank 0, over the particles they read (their selections,
    // share/docs/parallel.md); the serial run's gather is its particles.
    ParticleSelection<Dim> read;
    for (std::size_t k = 0; k < functions_.size(); ++k)
      if (due_[k] && !functions_[k]->distributed())
        read.add(functions_[k]->selection(materials_, setup_.h));
    const RunView<Dim> gathered = viewOf(reduction.gather(p_, read));
    if (reduction.writes())
      for (std::size_t k = 0; k < functions_.size(); ++k)
        if (due_[k] && !functions_[k]->distributed()) functions_[k]->execute(gathered);
  }
  if (parallel_) {
    const auto [taken, ofCase] = reduction.takeGathered(p_.owned);
    gathered_.add(taken, ofCase, reduction.takeNearby());
  }
  for (std::size_t k = 0; k < functions_.size(); ++k) {
    if (!due_[k]) continue;
    const double dt = functions_[k]->interval();
    nextSample_[k] = dt > 0 ? (std::floor(time_ / dt + 1e-9) + 1.0) * dt : time_;
  }
}

template <int Dim>
void Simulation<Dim>::run() {
  const RunControl& control = setup_.control;
  std::vector<std::string> names;
  for (const auto& f : functions_)
    names.push_back(f->name());
  log_.banner(setup_, p_, names, options_.soilDamping > 0.0);
  log_.start(time_);
  sampleFunctions();
  const double eps = 1e-12 * std::max(1.0, control.endTime);
  while (time_ < control.endTime - eps) {
    if (options_.maxSteps >= 0 && stepsDone_ >= options_.maxSteps) break;
    advance();
    sampleFunctions();
    const bool writeNow = writeDue_;
    if (writeNow && options_.writeResults) write();
    if (options_.progress)
      log_.progress(RunProgress{time_, control.endTime, step_, stepsDone_, lastAllowedDt_,
                                lastLimit_, p_.owned, lastStats_.all.maxSpeed, lastSoilSubSteps_},
                    writeNow);
    const int signal = stopSignal().load();
    if (const int sig = parallel_ ? parallel_->largestOverRanks(signal) : signal) {
      if (options_.writeResults && lastWritten_ != time_) write();
      log_.stopped(sig, time_, step_);
      break;
    }
  }
  // A run cut short by -steps keeps what it reached.
  if (options_.writeResults && stepsDone_ > 0 && lastWritten_ != time_) write();
  if (options_.writeResults && (!parallel_ || parallel_->functionReduction().writes()))
    for (auto& f : functions_)
      f->end();
  log_.gathered(gathered_);
  log_.end(time_, stepsDone_, p_.owned);
}

template class Simulation<2>;
template class Simulation<3>;

void runCase(const CaseDirectory& caseDir, std::ostream& log, const SolveOptions& options) {
  const RunControl control =
      RunControl::fromDictionary(Dictionary::fromFile(caseDir.systemFile("controlDict")));
  const std::filesystem::path particles = startTimeDirectory(caseDir, control).path / "particles";
  const ParticleFileInfo info = readParticleHeader(particles);
  const double available = availableMemoryBytes();
  log << "Memory: about " << bytesText(double(info.count) * solveBytesPerParticle(info.dimension))
      << " for " << info.count << " particles, " << bytesText(available) << " available"
      << std::endl;
  if (!options.force) requireRunFits(info, particles, available);
  if (info.dimension == 3) {
    Simulation<3> sim(caseDir, log, options);
    sim.run();
  } else {
    Simulation<2> sim(caseDir, log, options);
    sim.run();
  }
}

} // namespace sph
