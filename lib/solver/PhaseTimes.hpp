#pragma once
// Wall-clock seconds per phase of the step, for the log and the benchmark, and the scope
// that adds its own duration to one of them.
#include <omp.h>

namespace sph {

struct PhaseTimes {
  double neighbours = 0, walls = 0, rates = 0, integration = 0, output = 0, functions = 0;
  double reorder = 0; // the part of `neighbours` that permutes the particle arrays by cell
  double total() const { return neighbours + walls + rates + integration + output + functions; }
};

inline double wallClock() {
  return omp_get_wtime();
}

/// Adds the wall time from its construction to its end to `into`.
class ScopedPhaseTimer {
public:
  explicit ScopedPhaseTimer(double& into) : into_(into), start_(wallClock()) {}
  ~ScopedPhaseTimer() { into_ += wallClock() - start_; }
  ScopedPhaseTimer(const ScopedPhaseTimer&) = delete;
  ScopedPhaseTimer& operator=(const ScopedPhaseTimer&) = delete;

private:
  double& into_;
  double start_;
};

} // namespace sph
