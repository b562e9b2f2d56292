#include "parallel/CellOwners.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

// Two occupied cells on a 6 x 3 grid: every empty cell takes the nearer one's rank (the
// growth is ring by ring), and the occupied ones keep theirs.
TEST(CellOwnersTest, EmptyCellsTakeTheNearestOccupiedCellsRank) {
  const std::array<int, 2> dims{6, 3};
  std::vector<int> owner(18, -1);
  owner[0 + 6 * 1] = 0; // (0, 1)
  owner[5 + 6 * 1] = 1; // (5, 1)
  growCellOwners<2>(dims, owner);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 6; ++x)
      EXPECT_EQ(owner[static_cast<std::size_t>(x + 6 * y)], x < 3 ? 0 : 1) << x << ", " << y;
}

TEST(CellOwnersTest, GrowsIn3DAndLeavesAnUnoccupiedGridEmpty) {
  const std::array<int, 3> dims{3, 3, 3};
  std::vector<int> owner(27, -1);
  growCellOwners<3>(dims, owner);
  for (const int r : owner)
    EXPECT_EQ(r, -1);
  owner[13] = 2; // the centre
  growCellOwners<3>(dims, owner);
  for (const int r : owner)
    EXPECT_EQ(r, 2);
}

} // namespace
} // namespace sph
