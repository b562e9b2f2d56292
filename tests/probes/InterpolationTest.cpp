#include "probes/Interpolation.hpp"

#include "probes/ExactSum.hpp"
#include "probes/ProbeFixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace sph {
namespace {

// An nx x ny block of water particles of spacing dp from the origin.
ParticleSet<2> waterBlock(int nx, int ny, double dp) {
  ParticleSet<2> p;
  p.materialNames = {"water"};
  test::addBlock<2>(p, 0, Role::Water, {0, 0}, {1, 0}, {0, 1}, nx, ny, dp, 1000);
  return p;
}

TEST(ProbeInterpolation, KernelSumMatchesBruteForceAlsoOutsideTheBox) {
  const double dp = 0.1;
  ParticleSet<2> p = waterBlock(20, 10, dp);
  std::mt19937 rng(3);
  for (auto& x : p.position) // disorder, so that no symmetry hides a missed neighbour
    x += Vec<2>(std::uniform_real_distribution<>(-0.3, 0.3)(rng) * dp,
                std::uniform_real_distribution<>(-0.3, 0.3)(rng) * dp);
  for (KernelType k : {KernelType::CubicSpline, KernelType::WendlandC2}) {
    const double h = 1.3 * dp;
    const KernelInterpolator<2> c(
        p, [](std::size_t) { return true; }, h, k);
    std::uniform_real_distribution<> ux(-0.5, 2.5), uy(-0.5, 1.5);
    for (int trial = 0; trial < 300; ++trial) {
      const Vec<2> x(ux(rng), uy(rng));
      double brute = 0;
      withKernel<2>(k, h, [&](const auto& K) {
        for (std::size_t j = 0; j < p.size(); ++j)
          brute += p.mass[j] / p.density[j] * K.W((x - p.position[j]).norm());
      });
      ASSERT_NEAR(c.kernelSum(x), brute, 1e-12) << "at " << x.transpose();
    }
  }
}

TEST(ProbeInterpolation, KernelSumIsOneInsideAndHalfOnAFlatSurface) {
  const double dp = 0.02;
  const ParticleSet<2> p = waterBlock(40, 30, dp);
  const KernelInterpolator<2> c(
      p, [](std::size_t) { return true; }, 1.2 * dp, KernelType::CubicSpline);
  EXPECT_NEAR(c.kernelSum(Vec<2>(0.4, 0.3)), 1.0, 0.01);
  EXPECT_NEAR(c.kernelSum(Vec<2>(0.4, 0.6)), 0.5, 0.01);
  EXPECT_EQ(c.kernelSum(Vec<2>(0.4, 0.7)), 0.0);
}

// kernelSumExceeds compares the exact sum, rounded once, with the threshold: at thresholds on
// either side of it by an ulp and at it (where the double sum cannot decide) as at thresholds
// far from it, the same answers over the array and over the array shuffled.
TEST(ProbeInterpolation, KernelSumExceedsComparesTheExactSumInAnyOrder) {
  const double dp = 0.02;
  ParticleSet<2> p = waterBlock(30, 20, dp);
  std::mt19937 rng(5);
  std::uniform_real_distribution<> jitter(-0.2, 0.2);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.position[i] += Vec<2>(jitter(rng), jitter(rng)) * dp;
    p.density[i] *= 1.0 + 0.01 * jitter(rng);
  }
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  const ParticleSet<2> shuffled = test::pick(p, order);
  const auto all = [](std::size_t) { return true; };
  const KernelInterpolator<2> c(p, all, 1.2 * dp, KernelType::CubicSpline);
  const KernelInterpolator<2> d(shuffled, all, 1.2 * dp, KernelType::CubicSpline);
  std::uniform_real_distribution<> ux(0.0, 0.6), uy(0.3, 0.42); // inside and across the top
  for (int trial = 0; trial < 50; ++trial) {
    const Vec<2> x(ux(rng), uy(rng));
    ExactSum exact;
    c.forEachNeighbour(x, [&](std::size_t, double vw) { exact.add(vw); });
    const double e = exact.value();
    ASSERT_GT(e, 0.0) << "at " << x.transpose();
    const double below = std::nextafter(e, 0.0), above = std::nextafter(e, 2.0 * e);
    for (const KernelInterpolator<2>* k : {&c, &d}) {
      EXPECT_TRUE(k->kernelSumExceeds(x, below)) << "at " << x.transpose();
      EXPECT_FALSE(k->kernelSumExceeds(x, e)) << "at " << x.transpose();
      EXPECT_FALSE(k->kernelSumExceeds(x, above)) << "at " << x.transpose();
      EXPECT_TRUE(k->kernelSumExceeds(x, 0.5 * e));
      EXPECT_FALSE(k->kernelSumExceeds(x, 2.0 * e));
    }
  }
  EXPECT_FALSE(c.kernelSumExceeds(Vec<2>(0.3, 0.7), 0.0)) << "no neighbour: a sum of 0";
}

} // namespace
} // namespace sph
