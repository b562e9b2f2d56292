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
  const ParticleSet<2>& all = gather.gather(p, key, ParticleSelection<2>::all());
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all.owned, 4u);
  EXPECT_EQ(all.materialNames, p.materialNames);
  EXPECT_EQ(all.id, (std::vector<std::uint64_t>{11, 13, 10, 12}));
  EXPECT_EQ(all.mass, (std::vector<double>{1, 3, 0, 2}));
  EXPECT_EQ(gather.caseParticles(), 4u);
}

// With a selection only the particles inside it come, in the same order: the serial array
// restricted to them.
TEST(FirstRankGatherTest, HoldsTheSelectedParticlesOnlyInTheSameOrder) {
  ASSERT_EQ(worldRanks(), 1);
  ParticleSet<2> p;
  p.materialNames = {"water", "sand"};
  p.resize(6);
  for (std::size_t i = 0; i < 6; ++i) {
    p.id[i] = 10 + i;
    p.position[i] = Vec<2>(static_cast<double>(i), 0);
    p.material[i] = i % 2;
  }
  p.owned = 6;
  const std::vector<std::uint32_t> key{2, 0, 2, 1, 0, 1};
  ParticleSelection<2> s;
  s.add({-1, -1}, {2.5, 1}, {});                    // 0, 1, 2
  s.add(ParticleSelection<2>::ofMaterials({0, 1})); // the sand: 1, 3, 5
  FirstRankGather<2> gather;
  const ParticleSet<2>& some = gather.gather(p, key, s);
  EXPECT_EQ(some.owned, 5u);
  EXPECT_EQ(some.id, (std::vector<std::uint64_t>{11, 13, 15, 10, 12}));
  EXPECT_EQ(gather.caseParticles(), 6u);
  // The next sample with another selection: the kept buffers take its size.
  const ParticleSet<2>& none = gather.gather(p, key, ParticleSelection<2>());
  EXPECT_EQ(none.size(), 0u);
}

// The keys are the grid's indices, up to the CellList's 2^31 cells and beyond: the merge holds
// nothing a cell of the grid (before, a count a cell: 16 GB for these keys).
TEST(FirstRankGatherTest, MergesKeysOfAnyGridWithoutAnArrayOverItsCells) {
  ASSERT_EQ(worldRanks(), 1);
  ParticleSet<2> p;
  p.materialNames = {"water"};
  p.resize(5);
  for (std::size_t i = 0; i < 5; ++i)
    p.id[i] = 10 + i;
  p.owned = 5;
  const std::vector<std::uint32_t> key{4000000000u, 7, 4000000000u, 0, 7};
  FirstRankGather<2> gather;
  const ParticleSet<2>& all = gather.gather(p, key, ParticleSelection<2>::all());
  EXPECT_EQ(all.id, (std::vector<std::uint64_t>{13, 11, 14, 10, 12}));
}

TEST(FirstRankGatherTest, ASelectionAsBytesAndBackIsTheSame) {
  ParticleSelection<3> s;
  s.add({-ParticleSelection<3>::infinity(), 0.1, 0.2}, {0.3, 0.4, ParticleSelection<3>::infinity()},
        {1, 0, 1});
  s.add({1, 2, 3}, {4, 5, 6}, {});
  std::vector<char> bytes;
  packSelection(s, bytes);
  ParticleSelection<3> back;
  unpackSelection(bytes, back);
  ASSERT_EQ(back.regions.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(back.regions[k].lo, s.regions[k].lo);
    EXPECT_EQ(back.regions[k].hi, s.regions[k].hi);
    EXPECT_EQ(back.regions[k].materials, s.regions[k].materials);
  }
}

} // namespace
} // namespace sph
