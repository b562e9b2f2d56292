#pragma once
// system/controlDict: what a run does and how (keys documented in share/docs/sphSolve.md).
#include "kernels/Kernel.hpp"
#include "time/Integrator.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

/// h = hFactor dp unless controlDict says otherwise (sphGenerate sizes the walls by it).
inline constexpr double kDefaultHFactor = 1.2;

struct RunControl {
  std::string startFrom = "startTime"; // startTime | latestTime
  double startTime = 0.0;
  double endTime = 0.0;
  double writeInterval = 0.0;
  int dimension = 0; // 0: take it from the particle file
  KernelType kernel = KernelType::CubicSpline;
  double hFactor = kDefaultHFactor;
  double dp = 0.0; // 0: from the particle volumes m / rho_ref
  IntegratorType integrator = IntegratorType::Symplectic;
  double CFL = 0.2;
  // The soil at its own stable step inside the water's (time/SoilSubCycling.hpp; leapfrog).
  bool soilSubCycling = false;
  double maxDeltaT = 1e-2;
  double minDeltaT = 1e-10;
  std::optional<std::vector<double>> domainMin, domainMax;
  double logInterval = 5.0; // seconds of wall time between progress lines
  // soilDamping { coefficient c; until t; }: dynamic relaxation of the soil, a -= c v while
  // the simulated time is before `until` (physics/ViscousDampingSoil.hpp). Off: c = 0.
  double soilDamping = 0.0;      // 1/s
  double soilDampingUntil = 0.0; // s

  /// Reads and checks every key of controlDict except `functions` (read by the probes).
  static RunControl fromDictionary(const Dictionary& dict);
  /// Reads only the keys that fix the kernel and the spacing (dimension, kernel, hFactor, dp),
  /// for the tools that need no more (sphGenerate, sphProbe); the rest keep their defaults.
  static RunControl kernelFromDictionary(const Dictionary& dict);
};

} // namespace sph
