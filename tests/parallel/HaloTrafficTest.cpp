#include "parallel/HaloTraffic.hpp"

#include "parallel/CellOwners.hpp"
#include "parallel/HaloExchange.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace sph {
namespace {

// A regular lattice of `perAxis`^Dim particles a cell on a grid of unit cells over [0, hi].
// The occupied cells' owner is `rankOf` of their centre; the empty cells' (the padding ring)
// too with `Owners::Cut`, or the run's growth from the occupied ones (cellOwnersOfPartition,
// what sphDecompose -report counts) with `Owners::Grown`.
enum class Owners { Cut, Grown };

template <int Dim>
struct Lattice {
  CellList<Dim> grid;
  ParticleSet<Dim> p;
  std::vector<int> cellOwner, ownerOfParticle;
};

template <int Dim, class RankOf>
Lattice<Dim> lattice(const Vec<Dim>& hi, int perAxis, Owners owners, RankOf rankOf) {
  Lattice<Dim> l;
  l.grid.setup(Vec<Dim>::Zero(), hi, 1.0);
  const double dp = 1.0 / perAxis;
  std::array<int, Dim> n;
  int total = 1;
  for (int d = 0; d < Dim; ++d)
    total *= n[d] = static_cast<int>(hi[d] * perAxis);
  l.p.resize(static_cast<std::size_t>(total));
  l.p.owned = l.p.size();
  for (int k = 0; k < total; ++k) {
    int rest = k;
    for (int d = 0; d < Dim; ++d) {
      l.p.position[static_cast<std::size_t>(k)][d] = (rest % n[d] + 0.5) * dp;
      rest /= n[d];
    }
  }
  const OccupiedCells<Dim> cells = occupiedCells(l.grid, l.p, KindWeights{});
  std::vector<int> ownerOfCell;
  for (const Vec<Dim>& c : cells.centre)
    ownerOfCell.push_back(rankOf(c));
  for (std::size_t i = 0; i < l.p.owned; ++i)
    l.ownerOfParticle.push_back(ownerOfCell[cells.slotOfParticle[i]]);
  l.cellOwner = cellOwnersOfPartition(l.grid, cells, ownerOfCell);
  if (owners == Owners::Cut)
    for (std::uint32_t c = 0; c < l.grid.cellCount(); ++c)
      l.cellOwner[c] = rankOf(l.grid.centre(c));
  return l;
}

int half(const Vec<3>& c) {
  return c[0] < 2.0 ? 0 : 1;
}

// Two halves of a 4 x 2 x 2 cell block, 8 particles a cell, the cut plane x = 2 through the
// padding ring too: each half sends the 4 cells of its side of the cut, 32 particles, to the
// other, one message each way.
TEST(HaloTrafficTest, TwoHalvesExchangeTheOneCellLayerEachSideOfTheCut) {
  const Lattice<3> l = lattice<3>(Vec<3>(4, 2, 2), 2, Owners::Cut, half);
  ASSERT_EQ(l.p.owned, 128u);
  const std::vector<RankHalo> ranks =
      haloOfPartition(l.grid, l.cellOwner, l.p.position, l.ownerOfParticle, 2);
  ASSERT_EQ(ranks.size(), 2u);
  for (const RankHalo& r : ranks) {
    EXPECT_EQ(r.owned, 64u);
    EXPECT_EQ(r.sent, 32u);
    EXPECT_EQ(r.received, 32u);
    EXPECT_EQ(r.destinations, 1);
    EXPECT_EQ(r.sources, 1);
  }
  const HaloSummary s = summariseHalo(ranks);
  EXPECT_EQ(s.emptyRanks, 0u);
  EXPECT_EQ(s.maxCopies, 32u);
  EXPECT_DOUBLE_EQ(s.fraction, 0.5);
  EXPECT_DOUBLE_EQ(s.maxFraction, 0.5);
  EXPECT_EQ(s.maxItems, 32u);
  EXPECT_EQ(s.totalItems, 64u);
  EXPECT_EQ(s.maxDestinations, 1);
}

// The same halves with the run's owners of the padding ring: its cells on either side of the
// cut are one cell from both halves, and the tie goes to the lower cell index (CellOwners.hpp),
// here always a cell of x < 2. So the ring above and below the first column of x > 2 is rank
// 0's, and rank 1 sends that column's neighbours as well: both its columns, 64 particles.
TEST(HaloTrafficTest, TheRunsGrownPaddingGivesOneSideASecondLayer) {
  const Lattice<3> l = lattice<3>(Vec<3>(4, 2, 2), 2, Owners::Grown, half);
  const std::vector<RankHalo> ranks =
      haloOfPartition(l.grid, l.cellOwner, l.p.position, l.ownerOfParticle, 2);
  EXPECT_EQ(ranks[0].sent, 32u);
  EXPECT_EQ(ranks[1].sent, 64u);
  EXPECT_EQ(ranks[0].received, 64u);
  EXPECT_DOUBLE_EQ(summariseHalo(ranks).fraction, 96.0 / 128.0);
}

// Three strips of two columns on a 6 x 2 grid, one particle a cell, and a fourth rank with no
// cell: the middle strip sends both its columns, one to each side.
TEST(HaloTrafficTest, AMiddleStripSendsToBothSidesAndAnEmptyRankToNone) {
  const Lattice<2> l = lattice<2>(Vec<2>(6, 2), 1, Owners::Cut, [](const Vec<2>& c) {
    return std::clamp(static_cast<int>(std::floor(c[0] / 2.0)), 0, 2);
  });
  const std::vector<RankHalo> ranks =
      haloOfPartition(l.grid, l.cellOwner, l.p.position, l.ownerOfParticle, 4);
  const std::array<std::size_t, 4> sent{2, 4, 2, 0}, received{2, 4, 2, 0};
  const std::array<int, 4> destinations{1, 2, 1, 0};
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(ranks[r].sent, sent[r]) << r;
    EXPECT_EQ(ranks[r].received, received[r]) << r;
    EXPECT_EQ(ranks[r].destinations, destinations[r]) << r;
  }
  const HaloSummary s = summariseHalo(ranks);
  EXPECT_EQ(s.emptyRanks, 1u);
  EXPECT_EQ(s.maxCopies, 4u);
  EXPECT_DOUBLE_EQ(s.meanCopies, 2.0);
  EXPECT_DOUBLE_EQ(s.fraction, 8.0 / 12.0);
  EXPECT_DOUBLE_EQ(s.maxFraction, 1.0);
  EXPECT_EQ(s.totalItems, 8u);
  EXPECT_EQ(s.maxDestinations, 2);
  EXPECT_DOUBLE_EQ(s.meanDestinations, 1.0);
}

// The bytes of a halo copy, from the fields HaloExchange sends (3D): a refresh carries
// position, velocity (3 doubles each), density and pressure; the walls' refresh pressure,
// density, the 6 stress components and the ghost velocity; the build every field.
TEST(HaloTrafficTest, AHaloCopyCarriesTheBytesOfItsFields) {
  const HaloItemBytes b = haloItemBytes<3>(false);
  EXPECT_EQ(b.refresh, 64u);
  EXPECT_EQ(b.walls, 88u);
  // position, velocity 24 each; mass, density, pressure, plastic strain, id 8 each; stress
  // 48; material 2; role 1.
  EXPECT_EQ(b.build, 139u);
  EXPECT_EQ(haloItemBytes<2>(false).refresh, 48u);
  // With soil the refresh carries the stress too, the walls' their bed normal.
  const HaloItemBytes soil = haloItemBytes<3>(true);
  EXPECT_EQ(soil.refresh, 64u + 48u);
  EXPECT_EQ(soil.walls, 88u + 24u);
  EXPECT_EQ(soil.build, 139u);
}

} // namespace
} // namespace sph
