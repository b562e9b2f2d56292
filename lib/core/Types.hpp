#pragma once
// Vector and tensor types shared by every room of the library.
#include <Eigen/Core>
#include <Eigen/Geometry> // cross products, rotations
#include <array>
#include <cstdint>

namespace sph {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Symmetric 3x3 tensor stored as (xx, yy, zz, xy, yz, xz). Stress is always 3x3, even in
/// 2D (plane strain: sigma_zz evolves, share/docs/materials.md).
struct SymTensor {
  std::array<double, 6> c{0, 0, 0, 0, 0, 0};

  enum : int { XX = 0, YY = 1, ZZ = 2, XY = 3, YZ = 4, XZ = 5 };

  double& operator[](int k) { return c[k]; }
  double operator[](int k) const { return c[k]; }

  static SymTensor fromMatrix(const Mat3& m) {
    return SymTensor{{m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(1, 2), m(0, 2)}};
  }
  Mat3 matrix() const {
    Mat3 m;
    m << c[XX], c[XY], c[XZ], c[XY], c[YY], c[YZ], c[XZ], c[YZ], c[ZZ];
    return m;
  }
  double trace() const { return c[XX] + c[YY] + c[ZZ]; }
  bool operator==(const SymTensor&) const = default;
};

/// (sigma . g) restricted to the first Dim components.
template <int Dim>
inline Vec<Dim> stressDot(const SymTensor& s, const Vec<Dim>& g) {
  Vec<Dim> out;
  if constexpr (Dim == 2) {
    out[0] = s[SymTensor::XX] * g[0] + s[SymTensor::XY] * g[1];
    out[1] = s[SymTensor::XY] * g[0] + s[SymTensor::YY] * g[1];
  } else {
    out[0] = s[SymTensor::XX] * g[0] + s[SymTensor::XY] * g[1] + s[SymTensor::XZ] * g[2];
    out[1] = s[SymTensor::XY] * g[0] + s[SymTensor::YY] * g[1] + s[SymTensor::YZ] * g[2];
    out[2] = s[SymTensor::XZ] * g[0] + s[SymTensor::YZ] * g[1] + s[SymTensor::ZZ] * g[2];
  }
  return out;
}

/// What a particle is. Stored as one byte per particle.
enum class Role : std::uint8_t { Water = 0, Soil = 1, Wall = 2 };

inline const char* roleName(Role r) {
  switch (r) {
  case Role::Water:
    return "water";
  case Role::Soil:
    return "soil";
  case Role::Wall:
    return "wall";
  }
  return "unknown";
}

} // namespace sph
