#pragma once
// Rate of rotation (spin) of a material point: the antisymmetric part of the velocity
// gradient (the Jaumann rate of Bui et al. 2008, share/docs/materials.md), and the matching
// symmetric strain rate.
//
// Convention: (grad v)_ab = d v_a / d x_b, and
//   omega = (grad v - grad v^T) / 2,  omega_xy = (dv_x/dy - dv_y/dx) / 2,
//   omega_yz = (dv_y/dz - dv_z/dy) / 2, omega_xz = (dv_x/dz - dv_z/dx) / 2.
// A body spinning rigidly at angular velocity W about z (v = W x r) has omega_xy = -W.
#include "core/Types.hpp"

namespace sph {

struct Spin {
  double xy = 0.0, yz = 0.0, xz = 0.0;

  /// The full antisymmetric 3x3 matrix: row a, column b is omega_ab.
  Mat3 matrix() const {
    Mat3 w;
    w << 0.0, xy, xz, -xy, 0.0, yz, -xz, -yz, 0.0;
    return w;
  }
  bool operator==(const Spin&) const = default;
};

/// Spin from a velocity gradient (grad v)_ab = d v_a / d x_b; 2D: the in-plane block.
template <int Dim>
Spin spinFromVelocityGradient(const Eigen::Matrix<double, Dim, Dim>& g) {
  static_assert(Dim == 2 || Dim == 3);
  Spin w;
  w.xy = 0.5 * (g(0, 1) - g(1, 0));
  if constexpr (Dim == 3) {
    w.yz = 0.5 * (g(1, 2) - g(2, 1));
    w.xz = 0.5 * (g(0, 2) - g(2, 0));
  }
  return w;
}

/// Strain rate (tensor components, not engineering shear) from a velocity gradient;
/// 2D is plane strain: eps_dot_zz = eps_dot_xz = eps_dot_yz = 0.
template <int Dim>
SymTensor strainRateFromVelocityGradient(const Eigen::Matrix<double, Dim, Dim>& g) {
  static_assert(Dim == 2 || Dim == 3);
  SymTensor e;
  e[SymTensor::XX] = g(0, 0);
  e[SymTensor::YY] = g(1, 1);
  e[SymTensor::XY] = 0.5 * (g(0, 1) + g(1, 0));
  if constexpr (Dim == 3) {
    e[SymTensor::ZZ] = g(2, 2);
    e[SymTensor::YZ] = 0.5 * (g(1, 2) + g(2, 1));
    e[SymTensor::XZ] = 0.5 * (g(0, 2) + g(2, 0));
  }
  return e;
}

} // namespace sph
