#pragma once
// Wendland (1995) C2 kernel, support radius 2h, in the normalisation used by DualSPHysics.
#include <numbers>

namespace sph {

template <int Dim>
struct WendlandC2 {
  static constexpr const char* name = "wendlandC2";
  double h, invH, alpha;
  double gradientScale; // -5 alpha / h^2 of F, once per kernel instead of once per pair

  explicit WendlandC2(double smoothingLength)
      : h(smoothingLength), invH(1.0 / smoothingLength),
        alpha(Dim == 2 ? 7.0 / (4.0 * std::numbers::pi * h * h)
                       : 21.0 / (16.0 * std::numbers::pi * h * h * h)),
        gradientScale(-5.0 * alpha * invH * invH) {}

  double support() const { return 2.0 * h; }

  // W = alpha (1 - q/2)^4 (2q + 1), 0 <= q <= 2
  double W(double r) const {
    const double q = r * invH;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return alpha * t2 * t2 * (2.0 * q + 1.0);
  }

  /// (dW/dr)/r = -5 alpha (1 - q/2)^3 / h^2: no division by r, cheap in the pair loop.
  double F(double r) const {
    const double q = r * invH;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return gradientScale * t * t * t;
  }
};

} // namespace sph
