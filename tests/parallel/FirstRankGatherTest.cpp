#include "parallel/FirstRankGather.hpp"

#include "parallel/RankReductions.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

// On one rank (this test's) the gather holds this rank's owned particles, halo left out,
// merged by the cell of the last sort as the serial run's array has them.
TEST(FirstRankGatherTest, HoldsTheOwnedParticlesInTheOrderOfTheirLastSortsCell) {
  ASSERT_EQ(worldRanks(), 1);
  ParticleSet<2> p;
  p.materialNames = {"water"};
  p.resize(5);
  for (std::size_t i = 0; i < 5; ++i) {
    p.id[i] = 10 + i;
    p.mass[i] = static_cast<double>(i);
  }
  p.owned = 4; // one halo copy
  const std::vector<std::uint32_t> key{2, 0, 2, 1};
  FirstRankGather<2> gather;
  const ParticleSet<2>& all = gather.gather(p, key, 3);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all.owned, 4u);
  EXPECT_EQ(all.materialNames, p.materialNames);
  EXPECT_EQ(all.id, (std::vector<std::uint64_t>{11, 13, 10, 12}));
  EXPECT_EQ(all.mass, (std::vector<double>{1, 3, 0, 2}));
}

} // namespace
} // namespace sph
