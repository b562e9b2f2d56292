#pragma once
// Tait equation of state (Monaghan 1994, J. Comput. Phys. 110):
//   p = B [ (rho/rho0)^gamma - 1 ],  B = rho0 c0^2 / gamma.
#include <cmath>

namespace sph {

struct TaitEOS {
  double rho0 = 1000.0; // reference density, kg/m^3
  double c0 = 30.0;     // reference sound speed, m/s
  double gamma = 7.0;   // polytropic index

  double B() const { return rho0 * c0 * c0 / gamma; }

  /// The hot path: gamma = 7 is evaluated by three multiplications, not pow.
  double pressure(double rho) const {
    const double r = rho / rho0;
    if (gamma == 7.0) {
      const double r2 = r * r, r3 = r2 * r;
      return B() * (r3 * r3 * r - 1.0);
    }
    return B() * (std::pow(r, gamma) - 1.0);
  }

  /// Inverse of pressure(): the density that carries pressure p (initial hydrostatic state).
  double density(double p) const { return rho0 * std::pow(1.0 + p / B(), 1.0 / gamma); }

  /// Local sound speed c = sqrt(dp/drho).
  double soundSpeed(double rho) const { return c0 * std::sqrt(std::pow(rho / rho0, gamma - 1.0)); }
};

} // namespace sph
