#include "parallel/OccupiedCells.hpp"

#include "parallel/DecompositionSummary.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

// A row of 8 x 2 cells of size 1: water in cell (0, 0), soil in (7, 0), walls beside them, one
// diagonal to the water, and walls two cells or more from both.
struct Scene {
  CellList<2> grid;
  ParticleSet<2> p;
};

Scene scene() {
  Scene s;
  s.grid.setup(Vec<2>(0, 0), Vec<2>(8, 2), 1.0);
  const std::vector<std::pair<Vec<2>, Role>> particles{
      {Vec<2>(0.5, 0.5), Role::Water}, {Vec<2>(0.6, 0.4), Role::Wall}, // the water's cell
      {Vec<2>(1.5, 0.5), Role::Wall},                                  // beside the water
      {Vec<2>(1.5, 1.5), Role::Wall},                                  // diagonal to it
      {Vec<2>(2.5, 0.5), Role::Wall},  {Vec<2>(2.5, 1.5), Role::Wall}, // two cells away
      {Vec<2>(5.5, 0.5), Role::Wall},                                  // two from the soil
      {Vec<2>(6.5, 1.5), Role::Wall},                                  // diagonal to the soil
      {Vec<2>(7.5, 0.5), Role::Soil}};
  s.p.resize(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    s.p.position[i] = particles[i].first;
    s.p.role[i] = particles[i].second;
    s.p.id[i] = i;
  }
  s.p.owned = s.p.size();
  return s;
}

KindWeights weights() {
  KindWeights w;
  w.byRole = {1.0, 1.3, 0.3};
  w.wallFar = 0.05;
  return w;
}

// A wall costs `wall` where its cell's 3^D block holds water or soil (the wall pass scans it)
// and `wallFar` where it holds none (the pass skips it); exact sums of the weights.
TEST(OccupiedCells, AWallWeighsByTheFluidInItsBlock) {
  const Scene s = scene();
  const OccupiedCells<2> cells = occupiedCells(s.grid, s.p, weights());
  const auto weightAt = [&](double x, double y) {
    const std::uint32_t c = s.grid.cellOf(Vec<2>(x, y));
    for (std::size_t k = 0; k < cells.cell.size(); ++k)
      if (cells.cell[k] == c) return std::make_pair(cells.weight[k], int(cells.fluidNear[k]));
    ADD_FAILURE() << "no occupied cell at " << x << ", " << y;
    return std::make_pair(0.0, -1);
  };
  ASSERT_EQ(cells.cell.size(), 8u);
  EXPECT_EQ(weightAt(0.5, 0.5), std::make_pair(1.0 + 0.3, 1)); // water and a wall
  EXPECT_EQ(weightAt(1.5, 0.5), std::make_pair(0.3, 1));
  EXPECT_EQ(weightAt(1.5, 1.5), std::make_pair(0.3, 1));
  EXPECT_EQ(weightAt(2.5, 0.5), std::make_pair(0.05, 0));
  EXPECT_EQ(weightAt(2.5, 1.5), std::make_pair(0.05, 0));
  EXPECT_EQ(weightAt(5.5, 0.5), std::make_pair(0.05, 0));
  EXPECT_EQ(weightAt(6.5, 1.5), std::make_pair(0.3, 1)); // soil is fluid to the wall pass
  EXPECT_EQ(weightAt(7.5, 0.5), std::make_pair(1.3, 1));

  // The subdomains' weights are their cells': cut at x = 2, and the far walls counted.
  std::vector<int> ownerOfCell(cells.cell.size());
  for (std::size_t k = 0; k < cells.cell.size(); ++k)
    ownerOfCell[k] = cells.centre[k][0] < 2.0 ? 0 : 1;
  std::vector<int> ownerOfParticle(s.p.owned);
  for (std::size_t i = 0; i < s.p.owned; ++i)
    ownerOfParticle[i] = ownerOfCell[cells.slotOfParticle[i]];
  const DecompositionSummary sum = summarise(s.p, ownerOfParticle, cells, ownerOfCell, 2);
  EXPECT_DOUBLE_EQ(sum.subdomains[0].weight, 1.0 + 3 * 0.3);
  EXPECT_DOUBLE_EQ(sum.subdomains[1].weight, 3 * 0.05 + 0.3 + 1.3);
  EXPECT_EQ(sum.subdomains[0].farWalls, 0u);
  EXPECT_EQ(sum.subdomains[1].farWalls, 3u);
  EXPECT_EQ(sum.subdomains[1].particlesByRole[2], 4u);
}

// The default far wall: KindWeights::kWallFar; with the walls' own weight the kinds' alone.
TEST(OccupiedCells, FarWallsTakeTheirOwnWeight) {
  const Scene s = scene();
  KindWeights w = weights();
  w.wallFar = w[Role::Wall];
  double total = 0.0;
  for (const double x : occupiedCells(s.grid, s.p, w).weight)
    total += x;
  EXPECT_DOUBLE_EQ(total, 1.0 + 1.3 + 7 * 0.3);
  EXPECT_DOUBLE_EQ(KindWeights{}.wallFar, KindWeights::kWallFar);
}

} // namespace
} // namespace sph
