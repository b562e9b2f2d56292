#pragma once
// The parallel tests' grid split between two ranks: cells of size 1 from the origin to `hi`,
// rank 0 owning the cells whose centre lies at x < 2, rank 1 the others.
#include "neighbours/CellList.hpp"

#include <vector>

namespace sph::test {

struct TwoRankGrid {
  CellList<2> grid;
  std::vector<int> owner;
};

inline TwoRankGrid twoRankGrid(const Vec<2>& hi) {
  TwoRankGrid g;
  g.grid.setup(Vec<2>(0, 0), hi, 1.0);
  g.owner.assign(g.grid.cellCount(), 0);
  for (std::uint32_t c = 0; c < g.grid.cellCount(); ++c)
    g.owner[c] = g.grid.centre(c)[0] > 2.0 ? 1 : 0;
  return g;
}

} // namespace sph::test
