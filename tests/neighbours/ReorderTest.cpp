#include "neighbours/Reorder.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sph {
namespace {

TEST(ReorderTest, PermuteMovesEveryEntryAndKeepsTheHalo) {
  Reorder<2> reorder;
  std::vector<double> field{10, 11, 12, 13, 99}; // 4 owned, one halo entry
  reorder.permute(field, {2, 0, 3, 1});
  EXPECT_EQ(field, (std::vector<double>{12, 10, 13, 11, 99}));
}

// A field keeps its room through the swap with the scratch (a parallel run's, taken for its
// halo before the time loop), also the first field of its type, which meets an empty scratch.
TEST(ReorderTest, PermuteKeepsTheFieldsRoom) {
  Reorder<2> reorder;
  std::vector<double> first{10, 11, 12}, second{20, 21, 22};
  first.reserve(64);
  second.reserve(32);
  reorder.permute(first, {1, 2, 0});
  reorder.permute(second, {1, 2, 0});
  EXPECT_GE(first.capacity(), 64u);
  EXPECT_GE(second.capacity(), 32u);
  EXPECT_EQ(first, (std::vector<double>{11, 12, 10}));
  EXPECT_EQ(second, (std::vector<double>{21, 22, 20}));
}

// A field of the soil alone (zero at every other particle) through the soil's scratch holds
// what permute() gives, whatever the scratch array held before; the others' entries are zero.
TEST(ReorderTest, PermuteSoilEntriesGivesWhatPermuteGivesForASoilOnlyField) {
  Reorder<2> reorder;
  std::vector<double> stale{7, 7, 7, 7};
  reorder.permute(stale, {0, 1, 2, 3}); // the double scratch now holds other values
  const std::vector<std::uint32_t> order{3, 0, 2, 1};
  const std::vector<Role> before{Role::Water, Role::Soil, Role::Wall, Role::Soil};
  std::vector<Role> after(4);
  for (std::size_t k = 0; k < 4; ++k)
    after[k] = before[order[k]];
  SoilIndex soil;
  soil.build(after, after.size());
  std::vector<double> soilOnly{0, 5, 0, 6}, expected = soilOnly;
  reorder.permute(expected, order);
  reorder.permuteSoilEntries(soilOnly, order, soil, 0.0);
  EXPECT_EQ(soilOnly, expected);
  EXPECT_EQ(soilOnly, (std::vector<double>{6, 0, 0, 5}));
  std::vector<double> wallToo{0, 5, 9, 6}; // a wall's entry is written zero
  reorder.permuteSoilEntries(wallToo, order, soil, 0.0);
  EXPECT_EQ(wallToo, (std::vector<double>{6, 0, 0, 5}));
}

} // namespace
} // namespace sph
