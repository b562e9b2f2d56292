// The artificial stress of Gray, Monaghan & Swift (2001) at one point, against its principal
// frame: R^aa = -epsilon sigma^aa / rho^2 for the tensile principal stresses, else 0.
#include "physics/ArtificialStressGray2001.hpp"
#include "support/SymTensorChecks.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

namespace sph {
namespace {

constexpr double pi = std::numbers::pi;

using test::diag;
using test::expectTensorNear;
using test::rotated;

TEST(ArtificialStressGray2001, VanishesUnderCompression) {
  EXPECT_EQ(artificialStressOf(diag(-1e4, -2e4, -3e4), 2000.0, 0.5), SymTensor{});
  EXPECT_EQ(artificialStressOf(SymTensor{{-1e4, -2e4, -1.5e4, 5e3, 0, 0}}, 2000.0, 0.5),
            SymTensor{});
  EXPECT_EQ(artificialStressOf(SymTensor{{-1e4, -2e4, -1.5e4, 5e3, 1e3, -2e3}}, 2000.0, 0.5),
            SymTensor{});
  // 3D, compressive but beyond the Gershgorin shortcut: principal stresses all < 0
  const Mat3 Q = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const SymTensor comp = rotated(Q, diag(-1e3, -5e4, -2e4));
  expectTensorNear(artificialStressOf(comp, 2000.0, 0.5), SymTensor{}, 0.0, 1e-25);
  EXPECT_EQ(artificialStressOf(SymTensor{}, 2000.0, 0.5), SymTensor{});
}

TEST(ArtificialStressGray2001, PlaneStrainRotatedTension) {
  const double t = 4e3, p = 1e4, rho = 1800.0, k = -0.3 / (rho * rho);
  const Mat3 Q = Eigen::AngleAxisd(pi / 6, Vec3::UnitZ()).toRotationMatrix();
  const SymTensor sigma = rotated(Q, diag(t, -p, -2e3));
  ASSERT_NE(sigma[SymTensor::XY], 0.0);
  expectTensorNear(artificialStressOf(sigma, rho, 0.3), rotated(Q, diag(k * t, 0, 0)), 1e-12);
  // two tensile in-plane stresses and a tensile sigma_zz
  const SymTensor both = rotated(Q, diag(t, 2e3, 1e3));
  expectTensorNear(artificialStressOf(both, rho, 0.3), rotated(Q, diag(k * t, k * 2e3, k * 1e3)),
                   1e-12);
  // isotropic in-plane tension (no principal direction)
  expectTensorNear(artificialStressOf(diag(t, t, -p), rho, 0.3), diag(k * t, k * t, 0), 1e-14);
}

TEST(ArtificialStressGray2001, In3D) {
  const double rho = 2000.0, k = -0.5 / (rho * rho);
  const Mat3 Q = Eigen::AngleAxisd(1.1, Vec3(0.3, -1.0, 2.0).normalized()).toRotationMatrix();
  const SymTensor sigma = rotated(Q, diag(3e3, -1e4, 1e3));
  ASSERT_NE(sigma[SymTensor::XZ], 0.0);
  ASSERT_NE(sigma[SymTensor::YZ], 0.0);
  expectTensorNear(artificialStressOf(sigma, rho, 0.5), rotated(Q, diag(k * 3e3, 0, k * 1e3)),
                   1e-9);
  const SymTensor one = rotated(Q, diag(-3e3, -1e4, 2e3));
  expectTensorNear(artificialStressOf(one, rho, 0.5), rotated(Q, diag(0, 0, k * 2e3)), 1e-9);
}

} // namespace
} // namespace sph
