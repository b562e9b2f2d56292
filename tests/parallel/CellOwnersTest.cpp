#include "parallel/CellOwners.hpp"

#include <gtest/gtest.h>

#include <climits>

namespace sph {
namespace {

// Two occupied cells on a 6 x 3 grid: every empty cell takes the nearer one's rank (the
// growth is ring by ring), and the occupied ones keep theirs.
TEST(CellOwnersTest, EmptyCellsTakeTheNearestOccupiedCellsRank) {
  const std::array<int, 2> dims{6, 3};
  std::vector<int> owner(18, -1);
  owner[0 + 6 * 1] = 0; // (0, 1)
  owner[5 + 6 * 1] = 1; // (5, 1)
  growCellOwners<2>(dims, owner, INT_MAX);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 6; ++x)
      EXPECT_EQ(owner[static_cast<std::size_t>(x + 6 * y)], x < 3 ? 0 : 1) << x << ", " << y;
}

TEST(CellOwnersTest, GrowsIn3DAndLeavesAnUnoccupiedGridEmpty) {
  const std::array<int, 3> dims{3, 3, 3};
  std::vector<int> owner(27, -1);
  growCellOwners<3>(dims, owner, INT_MAX);
  for (const int r : owner)
    EXPECT_EQ(r, -1);
  owner[13] = 2; // the centre
  growCellOwners<3>(dims, owner, 1);
  for (const int r : owner)
    EXPECT_EQ(r, 2);
}

// The growth stops after its rings: on a 9 x 7 grid with rank 0's cell (1, 3) and rank 1's
// (6, 3), one ring gives each its 3 x 3 block (clipped at x = 0), two rings the 5 x 5 blocks,
// the cells between taking the nearer one's rank as an unbounded growth gives them, and the
// cells farther out none.
TEST(CellOwnersTest, TheGrowthStopsAfterItsRings) {
  const std::array<int, 2> dims{9, 7};
  const auto index = [](int x, int y) { return static_cast<std::size_t>(x + 9 * y); };
  std::vector<int> seeds(63, -1);
  seeds[index(1, 3)] = 0;
  seeds[index(6, 3)] = 1;
  std::vector<int> whole = seeds;
  growCellOwners<2>(dims, whole, INT_MAX);
  for (const int rings : {0, 1, 2}) {
    std::vector<int> owner = seeds;
    growCellOwners<2>(dims, owner, rings);
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 9; ++x) {
        const int far = std::min(std::max(std::abs(x - 1), std::abs(y - 3)),
                                 std::max(std::abs(x - 6), std::abs(y - 3)));
        EXPECT_EQ(owner[index(x, y)], far <= rings ? whole[index(x, y)] : -1)
            << rings << " rings, " << x << ", " << y;
      }
  }
  EXPECT_EQ(whole[index(3, 3)], 0); // nearer to (1, 3)
  EXPECT_EQ(whole[index(4, 0)], 0); // as near to both: the lower cell's, (1, 3), reached first
}

// A rank's window: the box of its cells grown by kWindowRings (3), clipped to the grid, and the
// owners of the window's cells those of the whole map.
TEST(CellOwnersTest, ARanksWindowIsTheBoxOfItsCellsAndThreeRings) {
  CellList<3> grid;
  grid.setup(Vec<3>::Zero(), Vec<3>(10, 10, 10), 1.0); // 12 cells an axis with the padding
  std::vector<int> owner(grid.cellCount(), 1);
  const auto index = [](int x, int y, int z) { return std::size_t(x + 12 * (y + 12 * z)); };
  for (int x = 4; x <= 5; ++x)
    for (int y = 3; y <= 6; ++y)
      owner[index(x, y, 5)] = 0;
  owner[index(11, 11, 11)] = 2;

  const std::vector<CellList<3>> windows = rankWindows<3>(grid, owner, 4);
  const CellList<3>& window = windows[0];
  EXPECT_EQ(window.windowFirst(), (std::array<int, 3>{1, 0, 2}));
  EXPECT_EQ(window.dims(), (std::array<int, 3>{8, 10, 7})); // y from 3 - 3 = 0 to 6 + 3
  const std::vector<int> mine = ownersInWindow<3>(owner, window);
  ASSERT_EQ(mine.size(), window.cellCount());
  int own = 0;
  for (std::uint32_t c = 0; c < mine.size(); ++c) {
    EXPECT_EQ(mine[c], owner[window.globalCell(c)]);
    own += mine[c] == 0;
  }
  EXPECT_EQ(own, 8); // all of rank 0's cells
  EXPECT_EQ(mine[window.localCell(static_cast<std::uint32_t>(index(4, 3, 5)))], 0);

  // A corner cell's window is clipped to the grid; a rank without cells has none.
  EXPECT_EQ(windows[2].dims(), (std::array<int, 3>{4, 4, 4}));
  EXPECT_EQ(windows[3].cellCount(), 0u);
  EXPECT_EQ(windows[1].cellCount(), grid.cellCount());
}

} // namespace
} // namespace sph
