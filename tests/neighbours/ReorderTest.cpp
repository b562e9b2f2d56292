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

// A soil-only field (zero at every other particle) permuted as permute() would: the soil's
// entries gathered, the others written zero, whatever the scratch array held before.
TEST(ReorderTest, PermuteSoilGivesWhatPermuteGivesForASoilOnlyField) {
  Reorder<2> reorder;
  std::vector<double> stale{7, 7, 7, 7};
  reorder.permute(stale, {0, 1, 2, 3}); // the double scratch now holds other values
  const std::vector<std::uint32_t> order{3, 0, 2, 1};
  const std::vector<Role> before{Role::Water, Role::Soil, Role::Wall, Role::Soil};
  std::vector<Role> after(4);
  for (std::size_t k = 0; k < 4; ++k)
    after[k] = before[order[k]];
  std::vector<double> soilOnly{0, 5, 0, 6}, expected = soilOnly;
  reorder.permute(expected, order);
  reorder.permuteSoil(soilOnly, order, after, 0.0);
  EXPECT_EQ(soilOnly, expected);
  EXPECT_EQ(soilOnly, (std::vector<double>{6, 0, 0, 5}));
}

} // namespace
} // namespace sph
