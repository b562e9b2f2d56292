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
    : case_(caseDir), log_(log), options_(options) {
  const Dictionary controlDict = Dictionary::fromFile(case_.systemFile("controlDict"));
  control_ = RunControl::fromDictionary(controlDict);
  if (options_.endTime >= 0) control_.endTime = options_.endTime;

  const Dictionary gDict = Dictionary::fromFile(case_.constantFile("g"));
  g_ = gDict.get<VecD>("g");
  gDict.checkUnknownKeys();

  const Dictionary materialsDict = Dictionary::fromFile(case_.constantFile("materials"));
  materials_ = MaterialTable::fromDictionary(materialsDict);
  materialsDict.checkUnknownKeys();
  if (options_.strengthReduction > 0) {
    MaterialTable reduced;
    for (Material m : materials_.all()) {
      if (auto* soil = std::get_if<DruckerPragerBui2008>(&m.model))
        soil->SRF = options_.strengthReduction;
      reduced.add(std::move(m));
    }
    reduced.setInteractions(materials_.interactions());
    materials_ = std::move(reduced);
  }

  if (std::filesystem::exists(case_.constantFile("wallPatches"))) {
    const Dictionary wp = Dictionary::fromFile(case_.constantFile("wallPatches"));
    for (const std::string& name : wp.keys()) {
      if (!wp.isDict(name)) wp.error(name, "expected a wall patch sub-dictionary");
      requirePlainKey(wp, name, "wall patch");
      const Dictionary& pd = wp.subDict(name);
      pd.allowKeys({"layers", "group", "thickness"}); // sphGenerate's own record
      patches_.push_back(WallPatch<Dim>::fromDictionary(name, pd, case_.root()));
    }
    wp.checkUnknownKeys();
  }

  const TimeDirectory start = startTimeDirectory(case_, control_);
  ParticleFileInfo info;
  p_ = readParticles<Dim>(start.path / "particles", &info);
  time_ = info.time;
  step_ = info.step;
  startTime_ = time_;
  if (control_.dimension != 0 && control_.dimension != Dim)
    controlDict.error("dimension", "is " + std::to_string(control_.dimension) +
                                       " but the particle file is " + std::to_string(Dim) + "D");
  if (p_.owned == 0) throw InputError((start.path / "particles").string() + ": no particles");

  buildPhases();
  setupDomain();

  // In-run functions (probes).
  if (const Dictionary* fd = controlDict.findSubDict("functions")) {
    const MakeRunFunction<Dim>& make = options_.functions.template make<Dim>();
    for (const std::string& name : fd->keys()) {
      if (!fd->isDict(name)) fd->error(name, "expected a function sub-dictionary { type ...; }");
      requirePlainKey(*fd, name, "function");
      if (!make)
        fd->error(name, "this program runs no in-run functions (it gives the solver no "
                        "RunFunctionFactory; sphSolve does)");
      functions_.push_back(make(name, fd->subDict(name), case_, time_));
    }
    nextSample_.assign(functions_.size(), time_);
  }
  controlDict.checkUnknownKeys();

  const std::size_t n = p_.size();
  state_.resize(n, hasSoil_, porous_);
  wallAccel_.assign(n, VecD::Zero());
  wallViscousVelocity_.assign(n, VecD::Zero());
  const bool bedFriction = std::any_of(phases_.begin(), phases_.end(), [](const PhaseConstants& c) {
    return c.bedFrictionTan > 0.0;
  });
  bedNormal_.assign(hasSoil_ && bedFriction ? n : 0, VecD::Zero());
  if (hasSoil_) artificialStress_.resize(n);
  order_.reserve(n);
  nextWrite_ = (std::floor(time_ / control_.writeInterval + 1e-9) + 1.0) * control_.writeInterval;
  // Walls take the velocity of their motion at the start time.
  moveWalls(time_, time_);
}

template <int Dim>
Simulation<Dim>::~Simulation() = default;

template <int Dim>
void Simulation<Dim>::buildPhases() {
  // Map the particle file's material names onto the case's materials and wall patches.
  const PhaseConstants* firstWater = nullptr;
  PhaseTable fromMaterials;
  for (std::uint16_t id = 0; id < materials_.size(); ++id) {
    const Material& m = materials_[id];
    PhaseConstants c;
    c.role = m.role();
    if (c.role == Role::Water) {
      const Water& w = m.water();
      c.rho0 = w.eos.rho0;
      c.B = w.eos.B();
      c.gamma = w.eos.gamma;
      c.c0 = w.eos.c0;
      c.alpha = w.alpha;
      c.beta = w.beta;
      c.nu = w.nu;
      c.delta = w.delta;
      maxNu_ = std::max(maxNu_, w.nu);
    } else {
      const DruckerPragerBui2008& soil = m.soil();
      c.rho0 = soil.rho;
      c.c0 = soil.soundSpeed();
      c.alpha = soil.alpha;
      c.beta = soil.beta;
      c.soil = soil.coefficients();
      c.soilModel = soil;
      c.artificialStressEpsilon = soil.artificialStressEpsilon;
      c.artificialStressN = soil.artificialStressN;
      c.soilDensityMin = soil.densityMin * soil.rho;
      c.soilDensityMax = soil.densityMax * soil.rho;
      const SoilWaterInteraction coupling = materials_.interactionOf(id);
      c.poreStress = coupling.stress;
      if (coupling.coupling == Coupling::Porous) {
        const double rhoW = materials_[coupling.water].water().eos.rho0;
        c.porous = true;
        c.solidFraction = 1.0 - coupling.drag.porosity;
        c.dragLinear = coupling.drag.linear();
        c.dragQuadratic = coupling.drag.quadratic(rhoW);
        leastPorosity_ = std::min(leastPorosity_, coupling.drag.porosity);
      }
      hasSoil_ = true;
    }
    fromMaterials.push_back(c);
  }
  for (const PhaseConstants& c : fromMaterials)
    if (c.role == Role::Water && !firstWater) firstWater = &c;

  const std::string prefix = WallPatch<Dim>::materialPrefix;
  phases_.clear();
  for (const std::string& name : p_.materialNames) {
    if (name.rfind(prefix, 0) == 0) {
      const std::string patch = name.substr(prefix.size());
      PhaseConstants c;
      c.role = Role::Wall;
      // sphGenerate gives wall particles the mass rho V with the first water's reference
      // density (the first material's without water): V_w = m_w / rho0 needs the same rho0.
      c.rho0 = fromMaterials.front().rho0;
      if (firstWater) {
        c.rho0 = firstWater->rho0;
        c.B = firstWater->B;
        c.gamma = firstWater->gamma;
        c.c0 = firstWater->c0;
      }
      for (std::size_t k = 0; k < patches_.size(); ++k)
        if (patches_[k].name == patch) c.patch = static_cast<int>(k);
      if (c.patch < 0) { // a patch sphGenerate did not record: a fixed free-slip wall
        WallPatch<Dim> wp;
        wp.name = patch;
        patches_.push_back(wp);
        c.patch = static_cast<int>(patches_.size() - 1);
      }
      c.noSlip = patches_[static_cast<std::size_t>(c.patch)].slip == Slip::NoSlip;
      c.bedFrictionTan = patches_[static_cast<std::size_t>(c.patch)].frictionTan();
      if (patches_[static_cast<std::size_t>(c.patch)].motion) movingWalls_ = true;
      phases_.push_back(c);
    } else {
      phases_.push_back(fromMaterials.at(materials_.index(name)));
    }
    soilAndWater_ = soilAndWater_ || phases_.back().role == Role::Water;
  }
  soilAndWater_ = soilAndWater_ && hasSoil_;
  porous_ = soilAndWater_ && std::any_of(phases_.begin(), phases_.end(),
                                         [](const PhaseConstants& c) { return c.porous; });
  // Every particle's role must agree with its material.
  for (std::size_t i = 0; i < p_.owned; ++i) {
    if (p_.material[i] >= phases_.size())
      throw InputError("particle id " + std::to_string(p_.id[i]) + ": material id " +
                       std::to_string(p_.material[i]) + " has no name in the particle file");
    if (phases_[p_.material[i]].role != p_.role[i])
      throw InputError("particle id " + std::to_string(p_.id[i]) + ": role " +
                       roleName(p_.role[i]) + " does not match its material '" +
                       p_.materialNames[p_.material[i]] + "'");
  }

  dp_ = control_.dp;
  if (dp_ <= 0) {
    dp_ = particleSpacing<Dim>(p_, [&](std::uint16_t m) { return phases_[m].rho0; });
    if (dp_ <= 0)
      throw InputError("cannot infer dp: no water or soil particle; set dp in controlDict");
  }
  h_ = control_.hFactor * dp_;
}

template <int Dim>
void Simulation<Dim>::setupDomain() {
  VecD lo, hi;
  if (control_.domainMin) {
    if (control_.domainMin->size() != Dim)
      throw InputError(case_.systemFile("controlDict").string() + ": domain min/max must have " +
                       std::to_string(Dim) + " components");
    for (int d = 0; d < Dim; ++d) {
      lo[d] = (*control_.domainMin)[static_cast<std::size_t>(d)];
      hi[d] = (*control_.domainMax)[static_cast<std::size_t>(d)];
    }
  } else { // the particles' bounding box, grown by half its size and four supports
    lo = p_.position[0];
    hi = lo;
    for (std::size_t i = 0; i < p_.owned; ++i) {
      lo = lo.cwiseMin(p_.position[i]);
      hi = hi.cwiseMax(p_.position[i]);
    }
    const VecD margin = (0.5 * (hi - lo)).array() + 8.0 * h_;
    lo -= margin;
    hi += margin;
  }
  cells_.setup(lo, hi, 2.0 * h_);
  for (std::size_t i = 0; i < p_.owned; ++i)
    if (!cells_.inside(p_.position[i]))
      throw InputError("particle id " + std::to_string(p_.id[i]) + " at " +
                       formatVec<Dim>(p_.position[i]) + " lies outside the domain " +
                       formatVec<Dim>(lo) + " - " + formatVec<Dim>(hi) +
                       " (system/controlDict domain { min; max; })");
}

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
  if (movingWalls_) reorder_.permute(wallAccel_, order_);
  if (control_.integrator == IntegratorType::Leapfrog) { // its rates carry over steps
    reorder_.permute(state_.accel, order_);
    reorder_.permute(state_.densityRate, order_);
    if (hasSoil_) {
      reorder_.permute(state_.strainRate, order_);
      reorder_.permute(state_.spin, order_);
    }
    if (soilAndWater_) {
      reorder_.permute(state_.waterAtSoil.pressure, order_);
      reorder_.permute(state_.waterAtSoil.density, order_);
    }
    if (porous_) reorder_.permute(state_.porosity, order_);
  }
  times_.reorder += now() - t0;
}

template <int Dim>
void Simulation<Dim>::moveWalls(double t0, double t1) {
  if (!movingWalls_) return;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < p_.owned; ++i) {
    if (p_.role[i] != Role::Wall) continue;
    const auto& motion = patches_[static_cast<std::size_t>(phases_[p_.material[i]].patch)].motion;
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
  withKernel<Dim>(control_.kernel, h_, [&](const auto& kernel) {
    if (porous_) {
      countPorousSoil<Dim>(p_, phases_, porousSoilBefore_);
      porosityOfPores<Dim>(kernel, cells_, p_, phases_, leastPorosity_, porousSoilBefore_,
                           state_.porosity);
    }
    wallAdami2012<Dim>(kernel, cells_, p_, phases_, wallAccel_, g_, wallViscousVelocity_,
                       bedNormal_, state_.porosity);
    const double t1 = now();
    times_.walls += t1 - t0;
    if (soilAndWater_) waterAtSoil<Dim>(kernel, cells_, p_, phases_, g_, state_.waterAtSoil);
    RateInputs<Dim> in{&p_,          &cells_,
                       &phases_,     &wallViscousVelocity_,
                       &bedNormal_,  soilAndWater_ ? &state_.waterAtSoil : nullptr,
                       g_,           h_,
                       control_.CFL, porous_ ? &state_.porosity : nullptr};
    stats = continuityMomentum<Dim>(kernel, in, pairFactors_, state_.accel, state_.densityRate);
    if (hasSoil_) {
      artificialStressGray2001<Dim>(p_, phases_, artificialStress_);
      const RateStats s =
          soilMomentumBui2008<Dim>(kernel, in, pairFactors_, artificialStress_, dp_,
                                   SoilRateOutputs<Dim>{&state_.accel, &state_.densityRate,
                                                        &state_.strainRate, &state_.spin});
      stats.maxAccel = std::max(stats.maxAccel, s.maxAccel);
      stats.maxSignal = std::max(stats.maxSignal, s.maxSignal);
      stats.maxSpeed = std::max(stats.maxSpeed, s.maxSpeed);
      stats.interactions += s.interactions;
      if (porous_) {
        const RateStats f = porousFlowBuiNguyen2017<Dim>(kernel, cells_, p_, phases_,
                                                         state_.porosity, g_, state_.accel);
        stats.maxAccel = std::max(stats.maxAccel, f.maxAccel);
        stats.maxDragRate = f.maxDragRate;
      }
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
  StepChoice c = chooseTimeStep(h_, control_.CFL, stats.maxSignal, stats.maxAccel, maxNu_,
                                control_.maxDeltaT, stats.maxDragRate);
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
    symplecticPredict(p_, state_, phases_, dt);
    times_.integration += now() - t0;
    moveWalls(t, t + 0.5 * dt);
    evaluate(t + 0.5 * dt);
    t0 = now();
    symplecticCorrect(p_, state_, phases_, dt);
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
    leapfrogKickDrift(p_, state_, phases_, dt);
    times_.integration += now() - t0;
    moveWalls(t, t + dt);
    lastStats_ = evaluate(t + dt);
    t0 = now();
    leapfrogKick(p_, state_, phases_, dt);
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
  symplecticRestore(p_, state_, phases_);
  moveWalls(time_ + dt, time_);
  if (options_.writeResults) {
    write();
    what << "; the last good state (t = " << time_ << " s) is in "
         << case_.timePath(time_).string();
  }
  throw RunError(what.str());
}

template <int Dim>
void Simulation<Dim>::write() {
  const double t0 = now();
  writeParticles<Dim>(case_.timePath(time_) / "particles", p_, time_, step_);
  lastWritten_ = time_;
  times_.output += now() - t0;
}

template <int Dim>
void Simulation<Dim>::banner() const {
  std::size_t count[3] = {0, 0, 0};
  for (std::size_t i = 0; i < p_.owned; ++i)
    ++count[static_cast<int>(p_.role[i])];
  const char* kernel = control_.kernel == KernelType::WendlandC2 ? "wendlandC2" : "cubicSpline";
  log_ << "sphSolve  case " << case_.root().string() << "\n"
       << "  dimension " << Dim << "D, particles " << p_.owned << " (water " << count[0]
       << ", soil " << count[1] << ", wall " << count[2] << ")\n"
       << "  kernel " << kernel << ", dp " << dp_ << " m, h " << h_ << " m (hFactor "
       << control_.hFactor << ")\n"
       << "  integrator "
       << (control_.integrator == IntegratorType::Symplectic ? "symplectic" : "leapfrog")
       << ", CFL " << control_.CFL << ", maxDeltaT " << control_.maxDeltaT << " s\n"
       << "  time " << time_ << " -> " << control_.endTime << " s, write every "
       << control_.writeInterval << " s, threads " << omp_get_max_threads() << "\n";
  if (control_.soilDamping > 0.0 && options_.soilDamping <= 0.0)
    log_ << "  soil damping " << control_.soilDamping
         << " 1/s until t = " << control_.soilDampingUntil << " s (dynamic relaxation)\n";
  for (const Material& m : materials_.all()) {
    log_ << "  material " << m.name << ": ";
    if (m.role() == Role::Water) {
      const Water& w = m.water();
      log_ << "water, rho0 " << w.eos.rho0 << ", c0 " << w.eos.c0 << ", gamma " << w.eos.gamma
           << ", alpha " << w.alpha << ", beta " << w.beta << ", nu " << w.nu << ", delta "
           << w.delta << "\n";
    } else {
      const DruckerPragerBui2008& d = m.soil();
      log_ << "Drucker-Prager, rho " << d.rho << ", E " << d.E << ", nu " << d.nu << ", c " << d.c
           << ", phi " << d.phi << ", psi " << d.psi << ", SRF " << d.SRF << "\n"
           << "    G " << d.shearModulus() << ", K " << d.bulkModulus() << ", alpha_phi "
           << d.alphaPhi() << ", alpha_psi " << d.alphaPsi() << ", k_c " << d.kc()
           << ", sound speed " << d.soundSpeed() << " m/s, artificial stress eps "
           << d.artificialStressEpsilon << " n " << d.artificialStressN << ", density range "
           << d.densityMin * d.rho << " - " << d.densityMax * d.rho << " kg/m^3\n";
      const SoilWaterInteraction c = materials_.interactionOf(materials_.index(m.name));
      if (c.coupling == Coupling::Porous)
        log_ << "    porous (with " << materials_[c.water].name << "): porosity " << c.drag.porosity
             << ", grain diameter " << c.drag.grainDiameter << " m, permeability "
             << c.drag.permeability() << " m^2, Ergun (" << c.drag.viscousCoefficient << " "
             << c.drag.inertialCoefficient << "), mu " << c.drag.dynamicViscosity << " Pa s\n";
    }
  }
  for (const WallPatch<Dim>& wp : patches_)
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
          RunView<Dim>{p_, time_, step_, h_, static_cast<int>(control_.kernel), dp_});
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
