#pragma once
// The member definitions of Simulation<Dim>, instantiated once per dimension by
// Simulation2D.cpp and Simulation3D.cpp. The rate evaluation inlines every physics pass for
// both kernels, the heaviest compile of the build (minutes under ASan): one file per
// dimension, so that the two compile side by side.
#include "solver/Simulation.hpp"

#include "core/ParticleSpacing.hpp"
#include "io/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "io/PlainName.hpp"
#include "physics/PorousFlowBuiNguyen2017.hpp"
#include "physics/SoilMomentumBui2008.hpp"
#include "physics/ViscousDampingSoil.hpp"
#include "solver/StopRequest.hpp"
#include "walls/WallAdami2012.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>

namespace sph {

namespace {

double now() {
  return omp_get_wtime();
}

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

template <int Dim>
std::string formatVec(const Vec<Dim>& v) {
  std::ostringstream o;
  o << "(";
  for (int d = 0; d < Dim; ++d)
    o << (d ? " " : "") << v[d];
  o << ")";
  return o.str();
}

} // namespace

template <int Dim>
Simulation<Dim>::Simulation(const CaseDirectory& caseDir, std::ostream& log, SolveOptions options)
    : Simulation(readCase<Dim>(caseDir), log, std::move(options)) {}

template <int Dim>
Simulation<Dim>::Simulation(CaseSetup<Dim> setup, std::ostream& log, SolveOptions options)
    : setup_(std::move(setup)), log_(log), options_(std::move(options)), control_(setup_.control) {
  p_ = std::move(setup_.particles);
  setup_.particles = ParticleSet<Dim>();
  time_ = setup_.time;
  step_ = setup_.step;
  startTime_ = time_;
  cells_.setup(setup_.domainLo, setup_.domainHi, 2.0 * setup_.h);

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
    nextSample_.assign(functions_.size(), time_);
  }

  const std::size_t n = p_.size();
  state_.resize(n, setup_.hasSoil, setup_.porous);
  wallAccel_.assign(n, VecD::Zero());
  wallViscousVelocity_.assign(n, VecD::Zero());
  bedNormal_.assign(setup_.hasSoil && setup_.bedFriction ? n : 0, VecD::Zero());
  if (setup_.hasSoil) artificialStress_.resize(n);
  order_.reserve(n);
  nextWrite_ = (std::floor(time_ / control_.writeInterval + 1e-9) + 1.0) * control_.writeInterval;
  // Walls take the velocity of their motion at the start time.
  moveWalls(time_, time_);
}

template <int Dim>
Simulation<Dim>::~Simulation() = default;

template <int Dim>
void Simulation<Dim>::sortByCell() {
  const std::size_t n = p_.owned;
  const std::size_t bad = cells_.build(p_.position, n, order_);
  if (bad != n)
    throw RunError("particle id " + std::to_string(p_.id[bad]) + " left the domain at " +
                   formatVec<Dim>(p_.position[bad]));
  const double t0 = now();
  reorder_.apply(p_, order_);
  // The walls' accelerations of the last moveWalls() belong to the particles, not to the
  // places in the arrays: the step's first evaluation reads them after this sort.
  if (setup_.movingWalls) reorder_.permute(wallAccel_, order_);
  if (control_.integrator == IntegratorType::Leapfrog) { // its rates carry over steps
    reorder_.permute(state_.accel, order_);
    reorder_.permute(state_.densityRate, order_);
    if (setup_.hasSoil) {
      reorder_.permute(state_.strainRate, order_);
      reorder_.permute(state_.spin, order_);
    }
    if (setup_.soilAndWater) {
      reorder_.permute(state_.waterAtSoil.pressure, order_);
      reorder_.permute(state_.waterAtSoil.density, order_);
    }
    if (setup_.porous) reorder_.permute(state_.porosity, order_);
  }
  times_.reorder += now() - t0;
}

template <int Dim>
void Simulation<Dim>::moveWalls(double t0, double t1) {
  if (!setup_.movingWalls) return;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p_.owned; ++i) {
    if (p_.role[i] != Role::Wall) continue;
    const auto& motion =
        setup_.patches[static_cast<std::size_t>(setup_.phases[p_.material[i]].patch)].motion;
    if (!motion) continue;
    if (t1 != t0) p_.position[i] = motion->move(p_.position[i], t0, t1);
    p_.velocity[i] = motion->pointVelocity(p_.position[i], t1);
    wallAccel_[i] = motion->pointAcceleration(p_.position[i], t1);
  }
}

template <int Dim>
RateStats Simulation<Dim>::evaluate(double t) {
  double t0 = now();
  RateStats stats;
  withKernel<Dim>(control_.kernel, setup_.h, [&](const auto& kernel) {
    if (setup_.porous) {
      countPorousSoil<Dim>(p_, setup_.phases, porousSoilBefore_);
      porosityOfPores<Dim>(kernel, cells_, p_, setup_.phases, setup_.leastPorosity,
                           porousSoilBefore_, state_.porosity);
    }
    wallAdami2012<Dim>(kernel, cells_, p_, setup_.phases, wallAccel_, setup_.g,
                       wallViscousVelocity_, bedNormal_, state_.porosity);
    const double t1 = now();
    times_.walls += t1 - t0;
    if (setup_.soilAndWater)
      waterAtSoil<Dim>(kernel, cells_, p_, setup_.phases, setup_.g, state_.waterAtSoil);
    RateInputs<Dim> in{&p_,
                       &cells_,
                       &setup_.phases,
                       &wallViscousVelocity_,
                       &bedNormal_,
                       setup_.soilAndWater ? &state_.waterAtSoil : nullptr,
                       setup_.g,
                       setup_.h,
                       control_.CFL,
                       setup_.porous ? &state_.porosity : nullptr};
    stats =
        waterContinuityMomentum<Dim>(kernel, in, pairFactors_, state_.accel, state_.densityRate);
    if (setup_.hasSoil) {
      artificialStressGray2001<Dim>(p_, setup_.phases, artificialStress_);
      stats.merge(soilMomentumBui2008<Dim>(kernel, in, pairFactors_, artificialStress_, setup_.dp,
                                           SoilRateOutputs<Dim>{&state_.accel, &state_.densityRate,
                                                                &state_.strainRate, &state_.spin}));
      if (setup_.porous)
        stats.merge(porousFlowBuiNguyen2017<Dim>(kernel, cells_, p_, setup_.phases, state_.porosity,
                                                 setup_.g, state_.accel));
      // A tool's damping (sphSafetyFactor's trials) replaces the case's settling phase.
      const double cd = options_.soilDamping > 0.0      ? options_.soilDamping
                        : t < control_.soilDampingUntil ? control_.soilDamping
                                                        : 0.0;
      viscousDampingSoil<Dim>(p_, cd, state_.accel);
    }
    times_.rates += now() - t1;
    return 0;
  });
  interactions_ += stats.interactions;
  return stats;
}

template <int Dim>
StepChoice Simulation<Dim>::chooseStep(const RateStats& stats) const {
  StepChoice c = chooseTimeStep(setup_.h, control_.CFL, stats.maxSignal, stats.maxAccel,
                                setup_.maxNu, control_.maxDeltaT, stats.maxDragRate);
  // Land exactly on the next write time and on endTime; split the last two steps evenly
  // so that no tiny step is left over.
  const double target = std::min(nextWrite_, control_.endTime);
  const double left = target - time_;
  if (left <= c.dt * (1.0 + 1e-9)) {
    c.dt = left;
    c.landing = true;
  } else if (left < 2.0 * c.dt) {
    c.dt = 0.5 * left; // the next step lands
  }
  return c;
}

template <int Dim>
void Simulation<Dim>::advance() {
  double t0 = now();
  sortByCell();
  times_.neighbours += now() - t0;

  const double t = time_;
  StepChoice choice;
  if (control_.integrator == IntegratorType::Symplectic) {
    const RateStats s0 = evaluate(t);
    choice = chooseStep(s0);
    lastStats_ = s0;
    const double dt = choice.dt;
    t0 = now();
    symplecticPredict(p_, state_, setup_.phases, dt);
    times_.integration += now() - t0;
    moveWalls(t, t + 0.5 * dt);
    evaluate(t + 0.5 * dt);
    t0 = now();
    symplecticCorrect(p_, state_, setup_.phases, dt);
    times_.integration += now() - t0;
    moveWalls(t + 0.5 * dt, t + dt);
  } else {
    if (!ratesValid_) {
      lastStats_ = evaluate(t);
      ratesValid_ = true;
    }
    choice = chooseStep(lastStats_);
    const double dt = choice.dt;
    t0 = now();
    leapfrogKickDrift(p_, state_, setup_.phases, dt);
    times_.integration += now() - t0;
    moveWalls(t, t + dt);
    lastStats_ = evaluate(t + dt);
    t0 = now();
    leapfrogKick(p_, state_, setup_.phases, dt);
    times_.integration += now() - t0;
    // The rates just evaluated saw the predicted velocity and density, not the closing
    // kick's; a run resumed from this write evaluates them from the written state. So does
    // the run going on, one evaluation a write, and a resume is exact (not off by the
    // scheme's truncation: 2e-7 m in 0.05 s of a tank).
    if (choice.landing) ratesValid_ = false;
  }
  lastAllowedDt_ = choice.allowed;
  lastLimit_ = choice.limit;
  checkState(choice.dt, choice.allowed);

  // Landing, the time is set to the write time itself (no round-off drift of the schedule);
  // otherwise it moves by the step the particles took.
  time_ = choice.landing ? std::min(nextWrite_, control_.endTime) : t + choice.dt;
  ++step_;
  ++stepsDone_;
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
  const bool collapse = allowed < control_.minDeltaT; // a landing step may be short by design
  if (bad == n && !collapse) return;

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
  } else {
    what << "the time step collapsed to " << allowed << " s (" << stepLimitName(lastLimit_)
         << " limit), below minDeltaT " << control_.minDeltaT << " s";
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
  throw RunError(what.str());
}

template <int Dim>
const CaseDirectory& Simulation<Dim>::outputDir() const {
  if (!setup_.caseDir) throw RunError("this run has no case directory to write into");
  return *setup_.caseDir;
}

template <int Dim>
void Simulation<Dim>::write() {
  const double t0 = now();
  writeParticles<Dim>(outputDir().timePath(time_) / "particles", p_, time_, step_);
  lastWritten_ = time_;
  times_.output += now() - t0;
}

template <int Dim>
void Simulation<Dim>::banner() const {
  std::size_t count[3] = {0, 0, 0};
  for (std::size_t i = 0; i < p_.owned; ++i)
    ++count[static_cast<int>(p_.role[i])];
  const char* kernel = control_.kernel == KernelType::WendlandC2 ? "wendlandC2" : "cubicSpline";
  log_ << "sphSolve  case " << (setup_.caseDir ? setup_.caseDir->root().string() : "(in memory)")
       << "\n"
       << "  dimension " << Dim << "D, particles " << p_.owned << " (water " << count[0]
       << ", soil " << count[1] << ", wall " << count[2] << ")\n"
       << "  kernel " << kernel << ", dp " << setup_.dp << " m, h " << setup_.h << " m (hFactor "
       << control_.hFactor << ")\n"
       << "  integrator "
       << (control_.integrator == IntegratorType::Symplectic ? "symplectic" : "leapfrog")
       << ", CFL " << control_.CFL << ", maxDeltaT " << control_.maxDeltaT << " s\n"
       << "  time " << time_ << " -> " << control_.endTime << " s, write every "
       << control_.writeInterval << " s, threads " << omp_get_max_threads() << "\n";
  if (control_.soilDamping > 0.0 && options_.soilDamping <= 0.0)
    log_ << "  soil damping " << control_.soilDamping
         << " 1/s until t = " << control_.soilDampingUntil << " s (dynamic relaxation)\n";
  for (const Material& m : setup_.materials.all()) {
    log_ << "  material " << m.name << ": ";
    m.describe(log_);
    if (m.role() == Role::Soil) {
      const SoilWaterInteraction c = setup_.materials.interactionOf(setup_.materials.index(m.name));
      if (c.coupling == Coupling::Porous)
        log_ << "    porous (with " << setup_.materials[c.water].name << "): porosity "
             << c.drag.porosity << ", grain diameter " << c.drag.grainDiameter
             << " m, permeability " << c.drag.permeability() << " m^2, Ergun ("
             << c.drag.viscousCoefficient << " " << c.drag.inertialCoefficient << "), mu "
             << c.drag.dynamicViscosity << " Pa s\n";
    }
  }
  for (const WallPatch<Dim>& wp : setup_.patches)
    log_ << "  wall patch " << wp.name << ": " << (wp.slip == Slip::NoSlip ? "noSlip" : "freeSlip")
         << (wp.motion ? ", prescribed motion" : "") << "\n";
  for (const auto& f : functions_)
    log_ << "  function " << f->name() << "\n";
  log_ << std::flush;
}

template <int Dim>
void Simulation<Dim>::progressLine(bool force) {
  const double wall = now();
  if (!force && wall - lastLog_ < control_.logInterval) return;
  lastLog_ = wall;
  const double elapsed = wall - wallStart_;
  const double simRate = (time_ - startTime_) / std::max(elapsed, 1e-9);
  const double eta = simRate > 0 ? (control_.endTime - time_) / simRate : -1;
  char line[256];
  std::snprintf(line, sizeof line,
                "t = %-10.6g step %-8ld dt %.3e (%s)  N %zu  |v|max %.4g m/s  %.3g ms/step  "
                "ETA %s",
                time_, step_, lastAllowedDt_, stepLimitName(lastLimit_), p_.owned,
                lastStats_.maxSpeed, 1e3 * elapsed / std::max<long>(stepsDone_, 1),
                formatDuration(eta).c_str());
  log_ << line << std::endl;
}

template <int Dim>
void Simulation<Dim>::run() {
  banner();
  wallStart_ = now();
  lastLog_ = wallStart_;
  // Runs that write nothing (sphBenchmark, sphSafetyFactor's trials) do not sample the in-run
  // functions either: their files would replace the series of the case's real run.
  const auto sample = [&]() {
    if (!options_.writeResults) return;
    const double t0 = now();
    for (std::size_t k = 0; k < functions_.size(); ++k) {
      if (time_ + 1e-12 < nextSample_[k]) continue;
      functions_[k]->execute(
          RunView<Dim>{p_, time_, step_, setup_.h, static_cast<int>(control_.kernel), setup_.dp});
      const double dt = functions_[k]->interval();
      nextSample_[k] = dt > 0 ? (std::floor(time_ / dt + 1e-9) + 1.0) * dt : time_;
    }
    times_.functions += now() - t0;
  };
  sample();
  const double eps = 1e-12 * std::max(1.0, control_.endTime);
  while (time_ < control_.endTime - eps) {
    if (options_.maxSteps >= 0 && stepsDone_ >= options_.maxSteps) break;
    advance();
    sample();
    const bool writeNow = time_ >= nextWrite_ - eps;
    if (writeNow) {
      if (options_.writeResults) write();
      nextWrite_ =
          (std::floor(time_ / control_.writeInterval + 1e-6) + 1.0) * control_.writeInterval;
    }
    if (options_.progress) progressLine(writeNow);
    if (const int sig = stopSignal().load()) {
      if (options_.writeResults && lastWritten_ != time_) write();
      log_ << "Stopped by signal " << sig << " at t = " << time_ << " s (step " << step_
           << "); the state is written. Resume with startFrom latestTime." << std::endl;
      break;
    }
  }
  // A run cut short by -steps keeps what it reached.
  if (options_.writeResults && stepsDone_ > 0 && lastWritten_ != time_) write();
  if (options_.writeResults)
    for (auto& f : functions_)
      f->end();
  const double elapsed = now() - wallStart_;
  const double ps = static_cast<double>(p_.owned) * static_cast<double>(stepsDone_);
  log_ << "End: t = " << time_ << " s, " << stepsDone_ << " steps in " << std::setprecision(4)
       << elapsed << " s wall, " << ps / std::max(elapsed, 1e-9) << " particle-steps/s"
       << std::endl;
}

} // namespace sph
