#pragma once
// One strength-reduction trial of sphSafetyFactor: the case run in memory from its start
// time to the trial's end time with every soil material's SRF set (eq. 14), writing nothing,
// and what its soil particles did.
#include "core/Types.hpp"
#include "io/CaseDirectory.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sph {

struct SafetyFactorSettings;

/// The soil particles of a run, by ascending id: positions at the start and at the end
/// (z = 0 in 2D).
struct SoilTrack {
  std::vector<std::uint64_t> id;
  std::vector<Vec3> start, end;
};

struct SlopeTrial {
  double srf = 1.0;
  double reachedTime = 0.0; // s: endTime, or the last good time of a run that stopped
  double wallSeconds = 0.0;
  std::string stopped; // the RunError of a run that could not go on; empty otherwise
  double dp = 0.0;     // particle spacing of the run, m
  SoilTrack soil;
};

/// The case of the trials, read once (solver/CaseSetup.hpp); each trial runs a copy of it in
/// memory with its strength reduced.
class SlopeCase {
public:
  /// Input errors throw InputError.
  SlopeCase(const CaseDirectory& caseDir, const SafetyFactorSettings& settings);
  ~SlopeCase();
  /// Runs the case at `srf` to settings.endTime with settings.damping. A run that fails (a
  /// particle leaves the domain, ...) is returned with `stopped` set.
  SlopeTrial run(double srf) const;
  int dimension() const;

private:
  struct Setup; // the CaseSetup of the case's dimension
  std::unique_ptr<const Setup> setup_;
};

/// max_i |end_i - start_i|, m.
double maxDisplacement(const SoilTrack& t);
/// max_i |end_i - ref.end_i| over the particles of both (matched by id), m: the displacement
/// relative to the reference run.
double maxRelativeDisplacement(const SoilTrack& t, const SoilTrack& ref);
/// The soil's extent along the last axis at the start plus one spacing, m.
double soilHeight(const SoilTrack& t, double dp, int dimension);

} // namespace sph
