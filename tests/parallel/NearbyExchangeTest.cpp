#include "parallel/NearbyExchange.hpp"

#include "parallel/RankReductions.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

// On one rank (this test's) the set holds this rank's owned particles inside the selection, in
// their order, with the fields a kernel sum reads, and no copy: there is no other rank. (On 2
// and 3 ranks: case.parallelSolve's mixing counts against the serial run's.)
TEST(NearbyExchangeTest, HoldsTheOwnedParticlesOfTheSelectionOnOneRank) {
  ASSERT_EQ(worldRanks(), 1);
  ParticleSet<2> p;
  p.materialNames = {"water", "sand"};
  p.resize(7);
  for (std::size_t i = 0; i < 7; ++i) {
    p.id[i] = 10 + i;
    p.position[i] = Vec<2>(static_cast<double>(i), 0);
    p.material[i] = i % 2;
    p.role[i] = i % 2 ? Role::Soil : Role::Water;
    p.mass[i] = 1.0 + static_cast<double>(i);
    p.density[i] = 1000.0 + static_cast<double>(i);
  }
  p.owned = 6; // one halo copy, left out
  NearbyExchange<2> nearby;
  const ParticleSet<2>& sand = nearby.collect(p, ParticleSelection<2>::ofMaterials({0, 1}), 0.5);
  EXPECT_EQ(nearby.own(), 3u);
  EXPECT_EQ(nearby.received(), 0u);
  EXPECT_EQ(sand.owned, 3u);
  EXPECT_EQ(sand.materialNames, p.materialNames);
  EXPECT_EQ(sand.id, (std::vector<std::uint64_t>{11, 13, 15}));
  EXPECT_EQ(sand.mass, (std::vector<double>{2, 4, 6}));
  EXPECT_EQ(sand.density, (std::vector<double>{1001, 1003, 1005}));
  EXPECT_EQ(sand.position[2], Vec<2>(5, 0));
  EXPECT_EQ(sand.role[0], Role::Soil);
  // The next sample with another selection: the kept buffers take its size.
  const ParticleSet<2>& all = nearby.collect(p, ParticleSelection<2>::all(), 0.5);
  EXPECT_EQ(all.owned, 6u);
  EXPECT_EQ(all.id[5], 15u);
  EXPECT_EQ(nearby.collect(p, ParticleSelection<2>(), 0.5).owned, 0u);
}

} // namespace
} // namespace sph
