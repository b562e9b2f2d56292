#pragma once
// Weakly compressible water (share/docs/materials.md, "Water"): Tait EOS, Monaghan artificial
// viscosity, optional laminar viscosity, delta-SPH density diffusion.
#include "materials/TaitEOS.hpp"

#include <iosfwd>

namespace sph {

class Dictionary;

struct Water {
  TaitEOS eos;
  double alpha = 0.01; // artificial viscosity, linear term (Monaghan 1992)
  double beta = 0.0;   // artificial viscosity, quadratic term
  double nu = 0.0;     // laminar kinematic viscosity, m^2/s (0 = off)
  double delta = 0.1;  // delta-SPH density diffusion coefficient (0 = off)

  /// The `type` that names the model in constant/materials.
  static constexpr const char* type = "water";
  /// Reads `type water;` material: rho0, c0, gamma, viscosity { alpha beta nu },
  /// densityDiffusion { delta }.
  static Water fromDictionary(const Dictionary& dict);
  /// Its constants on one line, for the run log.
  void describe(std::ostream& os) const;
};

} // namespace sph
