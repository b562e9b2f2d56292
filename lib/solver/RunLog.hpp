#pragma once
// What a run prints: the banner (the case as the solver read it), a progress line at most
// every logInterval seconds of wall time (simulated time, step, dt and what limited it, the
// particles, the fastest one, the cost of a step, the time left), and the closing lines.
#include "core/ParticleSet.hpp"
#include "solver/CaseSetup.hpp"
#include "time/StepControl.hpp"

#include <algorithm>
#include <iosfwd>
#include <string>
#include <vector>

namespace sph {

/// Where a run stands, for its progress line.
struct RunProgress {
  double time = 0.0, endTime = 0.0;
  long step = 0, stepsDone = 0;
  double allowedDt = 0.0;
  StepLimit limit = StepLimit::CFL;
  std::size_t particles = 0;
  double maxSpeed = 0.0;
  int soilSubSteps = 1; // the soil's sub-steps in the last step (soilSubCycling)
};

/// The particles a parallel run gathered to rank 0 for its in-run functions, and the copies
/// its ranks received of their neighbours' for the kernel sums of distributed ones
/// (RunReduction::withNearby).
struct GatheredCounts {
  std::size_t samples = 0, sum = 0, most = 0;
  std::size_t caseParticles = 0; // every rank's, at the last sample
  std::size_t nearbySum = 0, nearbyMost = 0;

  void add(std::size_t gathered, std::size_t ofCase, std::size_t nearby) {
    ++samples;
    sum += gathered;
    most = std::max(most, gathered);
    caseParticles = ofCase;
    nearbySum += nearby;
    nearbyMost = std::max(nearbyMost, nearby);
  }
};

class RunLog {
public:
  RunLog(std::ostream& out, double logInterval) : out_(out), logInterval_(logInterval) {}

  /// The case as the run will take it. toolDamping: a tool's soil damping replaces the
  /// case's settling phase (which is then not printed).
  template <int Dim>
  void banner(const CaseSetup<Dim>& setup, const ParticleSet<Dim>& p,
              const std::vector<std::string>& functions, bool toolDamping) const;
  /// The wall clock and simulated time the ETA counts from.
  void start(double time);
  /// A progress line, when logInterval has passed since the last one or `force`.
  void progress(const RunProgress& at, bool force);
  /// A stop signal's line: where the run stopped and how to resume.
  void stopped(int signal, double time, long step) const;
  /// The particles rank 0 gathered a sample (mean, most) against the case's, and the nearby
  /// copies the ranks received a sample (mean, most) when there were any.
  void gathered(const GatheredCounts& c) const;
  /// The closing line: simulated time reached, steps, wall time, particle-steps per second.
  void end(double time, long stepsDone, std::size_t particles) const;

private:
  std::ostream& out_;
  double logInterval_;
  double wallStart_ = 0.0, lastLine_ = 0.0, startTime_ = 0.0;
};

} // namespace sph
