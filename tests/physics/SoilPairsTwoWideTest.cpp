// The two-wide soil pairs must add the terms of the soil pass's pair-by-pair loop
// (physics/SoilMomentumBui2008.hpp) with the same bits, pair after pair: the soil's results
// stay bitwise the same with them.
#include "physics/SoilPairsTwoWide.hpp"

#include "kernels/CubicSpline.hpp"
#include "physics/ArtificialViscosityMonaghan1992.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace sph {
namespace {

#if defined(SPH_SOIL_PAIRS_TWO_WIDE)
bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

TEST(SoilPairsTwoWideTest, LanesAddThePairByPairTermsInOrder) {
  const double h = 0.0052, dp = 0.0025, alpha = 0.1, beta = 0.3, c0 = 80.0;
  const CubicSpline<2> kernel(h);
  const double eta2 = 0.01 * h * h, support2 = kernel.support() * kernel.support();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n = 64;
  std::vector<Vec<2>> x(n), v(n);
  std::vector<double> rho(n), mass(n), vol(n);
  std::vector<SymTensor> sigma(n);
  for (std::size_t j = 0; j < n; ++j) {
    x[j] = Vec<2>(unit(rng), unit(rng)) * 2.0 * h;
    v[j] = Vec<2>(unit(rng), unit(rng)) * 0.3; // approaching and receding pairs both
    rho[j] = 2650.0 * (1.0 + 0.01 * unit(rng));
    mass[j] = 2650.0 * dp * dp * (1.0 + 0.01 * unit(rng));
    vol[j] = mass[j] / rho[j];
    for (int k = 0; k < 6; ++k)
      sigma[j].c[k] = -1e3 + 5e2 * unit(rng);
  }
  const Vec<2> xi(0.1 * h, -0.2 * h), vi(0.05, -0.1);
  const double rhoi = 2650.0;
  std::vector<std::uint32_t> neighbours;
  for (std::uint32_t j = 0; j < n; ++j) {
    const double r2 = (xi - x[j]).squaredNorm();
    if (r2 > 0.0 && r2 < support2) neighbours.push_back(j);
  }
  ASSERT_GT(neighbours.size(), 20u);
  if (neighbours.size() % 2) neighbours.pop_back(); // an odd last one is the pass's, pair by pair

  // The soil pass's soil-soil pair, one by one.
  Vec<2> a = Vec<2>::Zero(), sumGV = Vec<2>::Zero(), sigmaGV = Vec<2>::Zero();
  Eigen::Matrix2d vGV = Eigen::Matrix2d::Zero();
  double drho = 0.0;
  int approaching = 0;
  for (const std::uint32_t j : neighbours) {
    const Vec<2> r = xi - x[j];
    const double r2 = r.squaredNorm(), F = kernel.F(std::sqrt(r2));
    const Vec<2> vij = vi - v[j];
    const double vr = vij.dot(r);
    approaching += vr < 0.0;
    drho += mass[j] * F * vr;
    const Vec<2> gV = (vol[j] * F) * r;
    sumGV += gV;
    sigmaGV += stressDot<2>(sigma[j], gV);
    vGV += v[j] * gV.transpose();
    a -= (mass[j] *
          artificialViscosityMonaghan1992Pair(vr, r2 + eta2, rhoi + rho[j], h, alpha, beta, c0) *
          F) *
         r;
  }
  EXPECT_GT(approaching, 5);
  EXPECT_LT(approaching, static_cast<int>(neighbours.size()) - 5);

  // The same pairs two at a time.
  const SoilPairsTwoWideInputs<CubicSpline<2>> c{x.data(),
                                                 v.data(),
                                                 rho.data(),
                                                 mass.data(),
                                                 vol.data(),
                                                 sigma.data(),
                                                 _mm_loadu_pd(xi.data()),
                                                 _mm_loadu_pd(vi.data()),
                                                 _mm_set1_pd(rhoi),
                                                 _mm_set1_pd(eta2),
                                                 _mm_set1_pd(h),
                                                 _mm_set1_pd(-alpha * c0),
                                                 _mm_set1_pd(beta),
                                                 KernelTwoWide<CubicSpline<2>>(kernel)};
  Vec<2> a2 = Vec<2>::Zero(), sumGV2 = Vec<2>::Zero(), sigmaGV2 = Vec<2>::Zero();
  Eigen::Matrix2d vGV2 = Eigen::Matrix2d::Zero();
  double drho2 = 0.0;
  SoilPairSums sums = SoilPairSums::load(a2, drho2, sumGV2, sigmaGV2, vGV2);
  for (std::size_t q = 0; q < neighbours.size(); q += 2) {
    const std::uint32_t j0 = neighbours[q], j1 = neighbours[q + 1];
    soilPairsTwoWide(c, j0, j1, _mm_set_pd((xi - x[j1]).squaredNorm(), (xi - x[j0]).squaredNorm()),
                     sums);
  }
  sums.store(a2, drho2, sumGV2, sigmaGV2, vGV2);
  EXPECT_TRUE(sameBits(drho2, drho));
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(sameBits(a2[k], a[k])) << k;
    EXPECT_TRUE(sameBits(sumGV2[k], sumGV[k])) << k;
    EXPECT_TRUE(sameBits(sigmaGV2[k], sigmaGV[k])) << k;
    for (int l = 0; l < 2; ++l)
      EXPECT_TRUE(sameBits(vGV2(k, l), vGV(k, l))) << k << l;
  }
  EXPECT_NE(a2, Vec<2>::Zero());
}
#endif

} // namespace
} // namespace sph
