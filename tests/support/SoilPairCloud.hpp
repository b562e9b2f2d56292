#pragma once
// Random soil neighbours of one soil particle and the soil pass's soil-soil pair term, pair by
// pair (physics/SoilMomentumBui2008.hpp), for the tests of the two- and four-wide soil pairs:
// the wide pairs must add the same terms with the same bits, pair after pair.
#include "core/Types.hpp"
#include "kernels/CubicSpline.hpp"
#include "physics/ArtificialViscosityMonaghan1992.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

namespace sph::test {

inline bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

/// The sums of one soil particle that its soil pairs add to.
struct SoilSums {
  Vec<2> a = Vec<2>::Zero(), sumGV = Vec<2>::Zero(), sigmaGV = Vec<2>::Zero();
  Eigen::Matrix2d vGV = Eigen::Matrix2d::Zero();
  double drho = 0.0;
};

/// Soil particles in a square of side 4h around i (0.1 h, -0.2 h) with random velocities
/// (approaching and receding pairs both), densities, masses and stresses.
struct SoilPairCloud {
  double h = 0.0052, dp = 0.0025, alpha = 0.1, beta = 0.3, c0 = 80.0;
  CubicSpline<2> kernel{h};
  double eta2 = 0.01 * h * h, support2 = kernel.support() * kernel.support();
  std::vector<Vec<2>> x, v;
  std::vector<double> rho, mass, vol;
  std::vector<SymTensor> sigma;
  Vec<2> xi{0.1 * h, -0.2 * h}, vi{0.05, -0.1};
  double rhoi = 2650.0;
  std::vector<std::uint32_t> neighbours; // 0 < r2 < support2, in index order

  explicit SoilPairCloud(std::size_t n = 64, unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    x.resize(n), v.resize(n), rho.resize(n), mass.resize(n), vol.resize(n), sigma.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      x[j] = Vec<2>(unit(rng), unit(rng)) * 2.0 * h;
      v[j] = Vec<2>(unit(rng), unit(rng)) * 0.3;
      rho[j] = 2650.0 * (1.0 + 0.01 * unit(rng));
      mass[j] = 2650.0 * dp * dp * (1.0 + 0.01 * unit(rng));
      vol[j] = mass[j] / rho[j];
      for (int k = 0; k < 6; ++k)
        sigma[j].c[k] = -1e3 + 5e2 * unit(rng);
    }
    for (std::uint32_t j = 0; j < n; ++j) {
      const double r2 = (xi - x[j]).squaredNorm();
      if (r2 > 0.0 && r2 < support2) neighbours.push_back(j);
    }
  }

  double r2(std::uint32_t j) const { return (xi - x[j]).squaredNorm(); }

  /// The soil pass's soil-soil pair (i, j) added to s; returns whether it approaches.
  bool addPair(std::uint32_t j, SoilSums& s) const {
    const Vec<2> r = xi - x[j];
    const double F = kernel.F(std::sqrt(r.squaredNorm()));
    const double vr = (vi - v[j]).dot(r);
    s.drho += mass[j] * F * vr;
    const Vec<2> gV = (vol[j] * F) * r;
    s.sumGV += gV;
    s.sigmaGV += stressDot<2>(sigma[j], gV);
    s.vGV += v[j] * gV.transpose();
    s.a -= (mass[j] *
            artificialViscosityMonaghan1992Pair(vr, r.squaredNorm() + eta2, rhoi + rho[j], h, alpha,
                                                beta, c0) *
            F) *
           r;
    return vr < 0.0;
  }

  /// The soil pass's sums of the pairs (i, j) for j in neighbours, one by one; fails the test
  /// where too few pairs approach or recede to test the viscosity's mask.
  SoilSums pairByPair(const std::vector<std::uint32_t>& some) const {
    SoilSums s;
    int approaching = 0;
    for (const std::uint32_t j : some)
      approaching += addPair(j, s);
    EXPECT_GT(approaching, 5);
    EXPECT_LT(approaching, static_cast<int>(some.size()) - 5);
    return s;
  }
};

/// Whether the sums have the same bits, each, and fail the test where not.
inline void expectSameBits(const SoilSums& wide, const SoilSums& single) {
  EXPECT_TRUE(sameBits(wide.drho, single.drho));
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(sameBits(wide.a[k], single.a[k])) << k;
    EXPECT_TRUE(sameBits(wide.sumGV[k], single.sumGV[k])) << k;
    EXPECT_TRUE(sameBits(wide.sigmaGV[k], single.sigmaGV[k])) << k;
    for (int l = 0; l < 2; ++l)
      EXPECT_TRUE(sameBits(wide.vGV(k, l), single.vGV(k, l))) << k << l;
  }
  EXPECT_NE(wide.a, Vec<2>::Zero());
}

} // namespace sph::test
