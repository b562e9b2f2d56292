// The four-wide soil pairs must add the terms of the soil pass's pair-by-pair loop
// (physics/SoilMomentumBui2008.hpp) with the same bits, pair after pair, the pairs left to the
// pass (walls, water, an artificial stress term) in their place among them: the soil's results
// stay bitwise the same with them.
#include "physics/SoilPairsFourWide.hpp"

#include "support/SoilPairCloud.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sph {
namespace {

#if defined(SPH_SOIL_PAIRS_FOUR_WIDE)
using test::SoilPairCloud;
using test::SoilSums;

TEST(SoilPairsFourWideTest, LanesAddThePairByPairTermsInOrder) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "the CPU has no AVX2";
  const SoilPairCloud cloud(96);
  const std::vector<std::uint32_t>& neighbours = cloud.neighbours;
  ASSERT_GT(neighbours.size(), 30u);
  // About one neighbour in four the pass's, pair by pair: runs of one to four lanes and more.
  std::vector<bool> plain(cloud.x.size());
  std::mt19937 rng(3);
  for (std::size_t j = 0; j < plain.size(); ++j)
    plain[j] = rng() % 4 != 0;

  // The soil pass's pairs, one by one.
  const SoilSums single = cloud.pairByPair(neighbours);

  // The plain ones four at a time, the others by the pass's loop in their place.
  const SoilPairsFourWideInputs c{cloud.x.data(),    cloud.v.data(),   cloud.rho.data(),
                                  cloud.mass.data(), cloud.vol.data(), cloud.sigma.data(),
                                  cloud.xi,          cloud.vi,         cloud.rhoi,
                                  cloud.eta2,        cloud.h,          -cloud.alpha * cloud.c0,
                                  cloud.beta};
  SoilSums wide;
  int byPass = 0;
  SoilPairSums sums = SoilPairSums::load(wide.a, wide.drho, wide.sumGV, wide.sigmaGV, wide.vGV);
  const auto one = [&](std::uint32_t j, double r2) {
    EXPECT_TRUE(test::sameBits(r2, cloud.r2(j)));
    ++byPass;
    sums.store(wide.a, wide.drho, wide.sumGV, wide.sigmaGV, wide.vGV);
    cloud.addPair(j, wide);
    sums = SoilPairSums::load(wide.a, wide.drho, wide.sumGV, wide.sigmaGV, wide.vGV);
  };
  // All the cloud one range of candidates: its neighbours in index order.
  const std::uint32_t range[2] = {0, static_cast<std::uint32_t>(cloud.x.size())};
  const std::size_t count = soilPairsFourWide(
      c, cloud.kernel, cloud.support2, range, 2,
      [&](std::uint32_t j) { return static_cast<bool>(plain[j]); }, one, sums);
  EXPECT_EQ(count, neighbours.size());
  sums.store(wide.a, wide.drho, wide.sumGV, wide.sigmaGV, wide.vGV);
  EXPECT_GT(byPass, 4);
  EXPECT_LT(byPass, static_cast<int>(neighbours.size()) / 2);
  test::expectSameBits(wide, single);
}
#endif

} // namespace
} // namespace sph
