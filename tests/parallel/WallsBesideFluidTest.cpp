#include "parallel/WallsBesideFluid.hpp"

#include "parallel/OccupiedCells.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

struct Placed {
  Vec<2> x;
  Role role;
};

// A run's rank owns the cells at x > 1 of a row of 8 x 2 cells; the water lies in its halo
// (x < 1), the soil in its own cells. Its walls beside the halo's water are beside fluid, as
// the wall pass finds them there, and every owned particle's answer is that of the whole case.
TEST(WallsBesideFluid, ARankFindsTheFluidOfItsHalo) {
  const std::vector<Placed> owned{{Vec<2>(1.5, 0.5), Role::Wall}, {Vec<2>(7.5, 0.5), Role::Soil},
                                  {Vec<2>(2.5, 1.5), Role::Wall}, {Vec<2>(1.4, 1.5), Role::Wall},
                                  {Vec<2>(6.5, 0.5), Role::Wall}, {Vec<2>(4.5, 0.5), Role::Wall},
                                  {Vec<2>(1.6, 0.4), Role::Wall}};
  const std::vector<Placed> halo{{Vec<2>(0.5, 1.5), Role::Wall}, {Vec<2>(0.5, 0.5), Role::Water}};
  CellList<2> sorted;
  sorted.setup(Vec<2>(0, 0), Vec<2>(8, 2), 1.0);
  std::vector<Vec<2>> x;
  for (const Placed& o : owned)
    x.push_back(o.x);
  std::vector<std::uint32_t> order;
  ASSERT_EQ(sorted.build(x, x.size(), order), x.size());
  // The owned particles in their sorted order, then the halo in its slots.
  std::vector<Role> role(owned.size() + halo.size());
  std::vector<std::uint32_t> key(owned.size());
  for (std::size_t k = 0; k < owned.size(); ++k) {
    role[k] = owned[order[k]].role;
    key[k] = sorted.globalCellOf(owned[order[k]].x);
  }
  std::vector<Vec<2>> haloX;
  for (const Placed& h : halo)
    haloX.push_back(h.x);
  std::vector<std::uint32_t> slot;
  sorted.buildHalo(haloX.data(), haloX.size(), owned.size(), slot);
  for (std::size_t k = 0; k < halo.size(); ++k)
    role[slot[k]] = halo[k].role;

  std::vector<std::uint32_t> fluidBefore;
  std::vector<std::uint8_t> near;
  fluidNearOwned<2>(sorted, role, key, fluidBefore, near);
  ASSERT_EQ(near.size(), owned.size());

  // The whole case: the same particles on one grid, their blocks from their own cells.
  CellList<2> grid;
  grid.setup(Vec<2>(0, 0), Vec<2>(8, 2), 1.0);
  ParticleSet<2> all;
  for (const auto* set : {&owned, &halo})
    for (const Placed& q : *set) {
      const std::size_t i = all.size();
      all.resize(i + 1);
      all.position[i] = q.x;
      all.role[i] = q.role;
    }
  all.owned = all.size();
  const OccupiedCells<2> cells = occupiedCells(grid, all, KindWeights{});
  int beside = 0;
  for (std::size_t k = 0; k < owned.size(); ++k) {
    const std::size_t i = order[k]; // its index in `all`
    EXPECT_EQ(near[k], cells.fluidNear[cells.slotOfParticle[i]]) << "owned particle " << i;
    beside += near[k];
  }
  // The two walls of cell (1, 0) and the one of (1, 1) by the halo's water, the soil and the
  // wall beside it; the walls of (2, 1) and (4, 0) have none.
  EXPECT_EQ(beside, 5);
  EXPECT_EQ(near[0] + near[1], 2); // cell (1, 0), sorted first: its walls
}

} // namespace
} // namespace sph
