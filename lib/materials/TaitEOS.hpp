#pragma once
// Tait equation of state (Monaghan 1994, J. Comput. Phys. 110):
//   p = B [ (rho/rho0)^gamma - 1 ],  B = rho0 c0^2 / gamma.
// B is evaluated once, at construction: the water pass and the porosity pass call pressure()
// for every water particle of every rate evaluation.
#include <cmath>

namespace sph {

class TaitEOS {
public:
  TaitEOS() = default;
  TaitEOS(double rho0, double c0, double gamma)
      : rho0_(rho0), c0_(c0), gamma_(gamma), B_(rho0 * c0 * c0 / gamma) {}

  double rho0() const { return rho0_; }   // reference density, kg/m^3
  double c0() const { return c0_; }       // reference sound speed, m/s
  double gamma() const { return gamma_; } // polytropic index
  double B() const { return B_; }         // stiffness rho0 c0^2 / gamma, Pa

  /// The hot path: gamma = 7 is evaluated by three multiplications, not pow.
  double pressure(double rho) const {
    const double r = rho / rho0_;
    if (gamma_ == 7.0) {
      const double r2 = r * r, r3 = r2 * r;
      return B_ * (r3 * r3 * r - 1.0);
    }
    return B_ * (std::pow(r, gamma_) - 1.0);
  }

  /// Inverse of pressure(): the density that carries pressure p (the initial hydrostatic
  /// state; Adami 2012, eq. 28, for walls and the water seen at soil particles).
  double density(double p) const { return rho0_ * std::pow(1.0 + p / B_, 1.0 / gamma_); }

  /// Local sound speed c = sqrt(dp/drho).
  double soundSpeed(double rho) const {
    return c0_ * std::sqrt(std::pow(rho / rho0_, gamma_ - 1.0));
  }

private:
  double rho0_ = 1000.0, c0_ = 30.0, gamma_ = 7.0;
  double B_ = rho0_ * c0_ * c0_ / gamma_;
};

} // namespace sph
