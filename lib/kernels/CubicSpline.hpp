#pragma once
// Cubic B-spline kernel (Monaghan & Lattanzio 1985), support radius 2h.
#include <numbers>

namespace sph {

template <int Dim>
struct CubicSpline {
  static constexpr const char* name = "cubicSpline";
  double h, invH, sigma;
  double gradientScale; // sigma / h^2 of F, once per kernel instead of once per pair

  explicit CubicSpline(double smoothingLength)
      : h(smoothingLength), invH(1.0 / smoothingLength),
        sigma(Dim == 2 ? 10.0 / (7.0 * std::numbers::pi * h * h)
                       : 1.0 / (std::numbers::pi * h * h * h)),
        gradientScale(sigma * invH * invH) {}

  double support() const { return 2.0 * h; }

  double W(double r) const {
    const double q = r * invH;
    if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return sigma * 0.25 * t * t * t;
    }
    return 0.0;
  }

  /// (dW/dr)/r, so that grad_i W_ij = (x_i - x_j) * F(r). Finite at r = 0.
  double F(double r) const {
    const double q = r * invH;
    const double s = gradientScale;
    if (q < 1.0) return s * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -s * 0.75 * t * t / q;
    }
    return 0.0;
  }
};

} // namespace sph
