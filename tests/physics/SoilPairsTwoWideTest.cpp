// The two-wide soil pairs must add the terms of the soil pass's pair-by-pair loop
// (physics/SoilMomentumBui2008.hpp) with the same bits, pair after pair: the soil's results
// stay bitwise the same with them.
#include "physics/SoilPairsTwoWide.hpp"

#include "support/SoilPairCloud.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

#if defined(SPH_SOIL_PAIRS_TWO_WIDE)
using test::SoilPairCloud;
using test::SoilSums;

TEST(SoilPairsTwoWideTest, LanesAddThePairByPairTermsInOrder) {
  const SoilPairCloud cloud;
  std::vector<std::uint32_t> neighbours = cloud.neighbours;
  ASSERT_GT(neighbours.size(), 20u);
  if (neighbours.size() % 2) neighbours.pop_back(); // an odd last one is the pass's, pair by pair

  // The soil pass's soil-soil pair, one by one.
  const SoilSums single = cloud.pairByPair(neighbours);

  // The same pairs two at a time.
  const SoilPairsTwoWideInputs<CubicSpline<2>> c{cloud.x.data(),
                                                 cloud.v.data(),
                                                 cloud.rho.data(),
                                                 cloud.mass.data(),
                                                 cloud.vol.data(),
                                                 cloud.sigma.data(),
                                                 _mm_loadu_pd(cloud.xi.data()),
                                                 _mm_loadu_pd(cloud.vi.data()),
                                                 _mm_set1_pd(cloud.rhoi),
                                                 _mm_set1_pd(cloud.eta2),
                                                 _mm_set1_pd(cloud.h),
                                                 _mm_set1_pd(-cloud.alpha * cloud.c0),
                                                 _mm_set1_pd(cloud.beta),
                                                 KernelTwoWide<CubicSpline<2>>(cloud.kernel)};
  SoilSums wide;
  SoilPairSums sums = SoilPairSums::load(wide.a, wide.drho, wide.sumGV, wide.sigmaGV, wide.vGV);
  for (std::size_t q = 0; q < neighbours.size(); q += 2) {
    const std::uint32_t j0 = neighbours[q], j1 = neighbours[q + 1];
    soilPairsTwoWide(c, j0, j1, _mm_set_pd(cloud.r2(j1), cloud.r2(j0)), sums);
  }
  sums.store(wide.a, wide.drho, wide.sumGV, wide.sigmaGV, wide.vGV);
  test::expectSameBits(wide, single);
}
#endif

} // namespace
} // namespace sph
