#pragma once
// A run of sphSolve: the case read once, then the time loop. Owns the particles and every
// work array, sized once, so that nothing is allocated inside the loop.
#include "core/ParticleSet.hpp"
#include "neighbours/CellList.hpp"
#include "neighbours/Reorder.hpp"
#include "physics/ArtificialStressGray2001.hpp"
#include "physics/WaterContinuityMomentum.hpp"
#include "solver/CaseSetup.hpp"
#include "solver/RunControl.hpp"
#include "solver/RunFunction.hpp"
#include "time/Integrator.hpp"
#include "time/StepControl.hpp"

#include <iosfwd>
#include <memory>
#include <vector>

namespace sph {

struct SolveOptions {
  long maxSteps = -1;       // stop after this many steps (benchmarks); -1: run to endTime
  bool writeResults = true; // false: no time directories and no in-run function output
  bool progress = true;     // progress lines
  bool force = false;       // run even when the particles seem not to fit in memory
  // sphSafetyFactor's trials: a damping that replaces the case's settling phase.
  double soilDamping = 0; // 1/s: physics/ViscousDampingSoil.hpp, 0: off
  // Makes controlDict's functions (the probes: probeFunctions() of probes/Probe.hpp); empty:
  // a case with functions is an InputError.
  RunFunctionFactory functions;
};

/// Wall-clock seconds per phase of the step, for the log and the benchmark.
struct PhaseTimes {
  double neighbours = 0, walls = 0, rates = 0, integration = 0, output = 0, functions = 0;
  double reorder = 0; // the part of `neighbours` that permutes the particle arrays by cell
  double total() const { return neighbours + walls + rates + integration + output + functions; }
};

template <int Dim>
class Simulation {
public:
  using VecD = Vec<Dim>;

  /// The case of readCase(caseDir) (solver/CaseSetup.hpp). Every input error is an InputError.
  Simulation(const CaseDirectory& caseDir, std::ostream& log, SolveOptions options = {});
  /// A case read or built in memory (resolveCase done).
  Simulation(CaseSetup<Dim> setup, std::ostream& log, SolveOptions options = {});
  ~Simulation();

  /// Runs to endTime (or maxSteps, or a stop signal). Throws RunError when the run fails,
  /// after writing the last good state.
  void run();
  /// One time step.
  void advance();

  double time() const { return time_; }
  long step() const { return step_; }
  const ParticleSet<Dim>& particles() const { return p_; }
  const RunControl& control() const { return control_; }
  double smoothingLength() const { return setup_.h; }
  double particleSpacing() const { return setup_.dp; }
  const PhaseTimes& phaseTimes() const { return times_; }
  std::size_t interactions() const { return interactions_; }
  long stepsDone() const { return stepsDone_; }
  /// Writes <t>/particles for the current time (atomic).
  void write();

private:
  void sortByCell();
  const CaseDirectory& outputDir() const;
  RateStats evaluate(double t);
  void moveWalls(double t0, double t1);
  StepChoice chooseStep(const RateStats& stats) const;
  /// dt the step taken, allowed the step the criteria allowed (the collapse check).
  void checkState(double dt, double allowed);
  void banner() const;
  void progressLine(bool force);

  CaseSetup<Dim> setup_; // its particles moved to p_
  std::ostream& log_;
  SolveOptions options_;
  const RunControl& control_;
  std::vector<std::uint32_t> porousSoilBefore_; // countPorousSoil, for the porosity pass

  ParticleSet<Dim> p_;
  IntegratorState<Dim> state_;
  std::vector<VecD> wallAccel_, wallViscousVelocity_;
  std::vector<VecD> bedNormal_; // friction walls' normals (walls/BedFrictionCoulomb.hpp); or empty
  ArtificialStressField artificialStress_;
  CellList<Dim> cells_;
  Reorder<Dim> reorder_;
  std::vector<std::uint32_t> order_;
  PairFactors pairFactors_; // per-pass factors of the water pass
  std::vector<std::unique_ptr<RunFunction<Dim>>> functions_;
  std::vector<double> nextSample_;

  double time_ = 0, lastAllowedDt_ = 0, nextWrite_ = 0, lastWritten_ = -1;
  long step_ = 0, stepsDone_ = 0;
  StepLimit lastLimit_ = StepLimit::CFL;
  bool ratesValid_ = false;
  RateStats lastStats_;
  std::size_t interactions_ = 0;
  PhaseTimes times_;
  double wallStart_ = 0, lastLog_ = 0, startTime_ = 0;
};

// Instantiated in Simulation2D.cpp and Simulation3D.cpp (members: SimulationMembers.hpp).
extern template class Simulation<2>;
extern template class Simulation<3>;

/// Runs the case in `caseDir` with the dimension its particle file declares.
void runCase(const CaseDirectory& caseDir, std::ostream& log, const SolveOptions& options);

} // namespace sph
