#pragma once
// system/safetyFactorDict: how sphSafetyFactor searches the factor of safety of a slope by
// strength reduction (eq. 14, share/docs/materials.md `SRF`). Keys: share/docs/sphSafetyFactor.md.
#include <filesystem>

namespace sph {

class Dictionary;

struct SafetyFactorSettings {
  double srfLow = 1.0;  // the bracket's lower end: the reference trial, must stand
  double srfHigh = 0.0; // the bracket's upper end: must fail
  double tolerance = 0.02;
  double endTime = 0.0;                // s of simulated time per trial, from the case's start time
  double displacementThreshold = 0.05; // fraction of height
  double height = 0.0;  // m, the slope height; 0: the soil's extent along the last axis
  double damping = 0.0; // 1/s, physics/ViscousDampingSoil.hpp; 0: off

  /// Reads and checks every key (InputError naming file, line and key).
  static SafetyFactorSettings fromDictionary(const Dictionary& dict, double startTime);
  static SafetyFactorSettings fromFile(const std::filesystem::path& file, double startTime);
};

} // namespace sph
