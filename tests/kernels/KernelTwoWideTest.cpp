#include "kernels/KernelTwoWide.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace sph {
namespace {

#if defined(SPH_KERNEL_TWO_WIDE)
// The two-wide F must give the scalar F's bits in both lanes, across the support (both branches
// of the cubic spline, q = 1 and q = 2 themselves) and at its edge: the water pairs' results
// stay bitwise the same with it (physics/WaterPairsTwoWide.hpp).
template <class K>
void expectSameBits(const K& k) {
  const KernelTwoWide<K> lanes(k);
  const double support2 = k.support() * k.support();
  int checked = 0;
  for (double r2 = 1e-6 * support2; r2 < 1.01 * support2; r2 += 0.00071 * support2) {
    for (const double r2b : {r2, k.h * k.h, support2, std::nextafter(support2, 0.0)}) {
      alignas(16) double out[2];
      _mm_store_pd(out, lanes.F(_mm_set_pd(r2b, r2)));
      const double want0 = k.F(std::sqrt(r2)), want1 = k.F(std::sqrt(r2b));
      EXPECT_EQ(std::memcmp(&out[0], &want0, sizeof(double)), 0) << "r2 = " << r2;
      EXPECT_EQ(std::memcmp(&out[1], &want1, sizeof(double)), 0) << "r2 = " << r2b;
      ++checked;
    }
  }
  EXPECT_GT(checked, 5000);
}

TEST(KernelTwoWideTest, CubicSplineLanesGiveTheScalarBits) {
  expectSameBits(CubicSpline<2>(0.0052));
  expectSameBits(CubicSpline<3>(0.012));
  EXPECT_TRUE(KernelTwoWide<CubicSpline<2>>::available);
}

TEST(KernelTwoWideTest, WendlandC2LanesGiveTheScalarBits) {
  expectSameBits(WendlandC2<2>(0.0052));
  expectSameBits(WendlandC2<3>(0.012));
  EXPECT_TRUE(KernelTwoWide<WendlandC2<2>>::available);
}
#endif

} // namespace
} // namespace sph
