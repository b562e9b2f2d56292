#include "parallel/CellPartition.hpp"

#include "parallel/DecompositionSummary.hpp"
#include "parallel/OccupiedCells.hpp"
#include "parallel/SubdomainParticles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace sph {
namespace {

// Particles on a lattice of spacing dp (a power of two: cells end exactly on the lattice) over [0,
// nx dp] x [0, ny dp] (x [0, nz dp]), in a grid of cells 2 dp wide: four particles a cell in 2D.
template <int Dim>
struct Block {
  ParticleSet<Dim> p;
  CellList<Dim> grid;
};

template <int Dim>
Block<Dim> block(const std::array<int, Dim>& n, double dp, Role role = Role::Water) {
  Block<Dim> b;
  Vec<Dim> hi;
  for (int d = 0; d < Dim; ++d)
    hi[d] = n[d] * dp;
  b.grid.setup(Vec<Dim>::Zero(), hi, 2.0 * dp);
  std::array<int, Dim> k{};
  std::uint64_t id = 0;
  while (k[Dim - 1] < n[Dim - 1]) {
    const std::size_t i = b.p.size();
    b.p.resize(i + 1);
    for (int d = 0; d < Dim; ++d)
      b.p.position[i][d] = (k[d] + 0.5) * dp;
    b.p.role[i] = role;
    b.p.id[i] = id++;
    for (int d = 0; d < Dim && ++k[d] == n[d] && d < Dim - 1; ++d)
      k[d] = 0;
  }
  b.p.owned = b.p.size();
  b.p.materialNames = {"water"};
  return b;
}

template <int Dim>
void expectEveryCellOnce(const OccupiedCells<Dim>& cells, const std::vector<int>& owner,
                         int parts) {
  ASSERT_EQ(owner.size(), cells.cell.size());
  EXPECT_EQ(std::set<std::uint32_t>(cells.cell.begin(), cells.cell.end()).size(),
            cells.cell.size());
  for (int o : owner) {
    EXPECT_GE(o, 0);
    EXPECT_LT(o, parts);
  }
}

double imbalanceOf(const ParticleSet<2>& p, const OccupiedCells<2>& cells,
                   const std::vector<int>& ownerOfCell, int parts) {
  std::vector<int> ownerOfParticle(p.owned);
  for (std::size_t i = 0; i < p.owned; ++i)
    ownerOfParticle[i] = ownerOfCell[cells.slotOfParticle[i]];
  return summarise(p, ownerOfParticle, cells, ownerOfCell, parts).imbalance();
}

TEST(CellPartition, CoversEveryOccupiedCellOnceAndBalances) {
  for (PartitionMethod method :
       {PartitionMethod::RecursiveCoordinateBisection, PartitionMethod::HilbertSpaceFillingCurve}) {
    const Block<2> b = block<2>({40, 24}, 0.125);
    const OccupiedCells<2> cells = occupiedCells(b.grid, b.p, KindWeights{});
    ASSERT_EQ(cells.cell.size(), 20u * 12u);
    const std::vector<int> owner = partitionCells(cells, 3, method);
    expectEveryCellOnce(cells, owner, 3);
    EXPECT_EQ(std::set<int>(owner.begin(), owner.end()).size(), 3u) << methodName(method);
    // 240 cells of equal weight: 80 each, within a few cells.
    EXPECT_LT(imbalanceOf(b.p, cells, owner, 3), 1.05) << methodName(method);
  }
}

TEST(CellPartition, ParticlesOfACellShareItsOwner) {
  // Particles exactly on cell faces (x = 0.25, 0.5, ...: a cut of RCB lies on such a face)
  // belong to one cell each, so to one subdomain.
  Block<2> b = block<2>({40, 4}, 0.125);
  for (std::size_t i = 0; i < b.p.owned; ++i)
    b.p.position[i][0] = std::round(b.p.position[i][0] / 0.25) * 0.25;
  const OccupiedCells<2> cells = occupiedCells(b.grid, b.p, KindWeights{});
  const std::vector<int> owner =
      partitionCells(cells, 4, PartitionMethod::RecursiveCoordinateBisection);
  expectEveryCellOnce(cells, owner, 4);
  for (std::size_t i = 0; i < b.p.owned; ++i)
    EXPECT_EQ(cells.cell[cells.slotOfParticle[i]], b.grid.cellOf(b.p.position[i]));
}

TEST(CellPartition, WeightsShiftTheBalance) {
  // Water on the left half, soil on the right; soil three times dearer: the subdomain of the
  // left end takes more cells than that of the right end.
  Block<2> b = block<2>({40, 8}, 0.125);
  for (std::size_t i = 0; i < b.p.owned; ++i)
    b.p.role[i] = b.p.position[i][0] < 2.5 ? Role::Water : Role::Soil;
  KindWeights w;
  w.byRole = {1.0, 3.0, 1.0};
  const OccupiedCells<2> cells = occupiedCells(b.grid, b.p, w);
  const OccupiedCells<2> even = occupiedCells(b.grid, b.p, KindWeights{});
  const std::vector<int> byWeight =
      partitionCells(cells, 2, PartitionMethod::RecursiveCoordinateBisection);
  const std::vector<int> byCount =
      partitionCells(even, 2, PartitionMethod::RecursiveCoordinateBisection);
  expectEveryCellOnce(cells, byWeight, 2);
  const auto cellsOf = [](const std::vector<int>& owner, int part) {
    return std::count(owner.begin(), owner.end(), part);
  };
  EXPECT_EQ(cellsOf(byCount, 0), cellsOf(byCount, 1));
  const int ownerLeft = byWeight.front(); // the lowest cell index is at the left end
  EXPECT_GT(cellsOf(byWeight, ownerLeft), cellsOf(byWeight, 1 - ownerLeft) * 3 / 2);
  EXPECT_LT(imbalanceOf(b.p, cells, byWeight, 2), 1.15);
  EXPECT_GT(imbalanceOf(b.p, cells, byCount, 2), 1.4); // what the weights correct
}

TEST(CellPartition, MoreSubdomainsThanCellsLeavesSomeEmpty) {
  const Block<2> b = block<2>({6, 2}, 0.125); // 3 x 1 cells
  const OccupiedCells<2> cells = occupiedCells(b.grid, b.p, KindWeights{});
  ASSERT_EQ(cells.cell.size(), 3u);
  const std::vector<int> owner =
      partitionCells(cells, 5, PartitionMethod::RecursiveCoordinateBisection);
  expectEveryCellOnce(cells, owner, 5);
  std::vector<int> ownerOfParticle(b.p.owned);
  for (std::size_t i = 0; i < b.p.owned; ++i)
    ownerOfParticle[i] = owner[cells.slotOfParticle[i]];
  const DecompositionSummary s = summarise(b.p, ownerOfParticle, cells, owner, 5);
  EXPECT_EQ(s.emptySubdomains(), 2u);
  const auto sets = splitByOwner(b.p, ownerOfParticle, 5);
  std::size_t total = 0, empty = 0;
  for (const auto& set : sets) {
    total += set.owned;
    empty += set.owned == 0;
    EXPECT_EQ(set.materialNames, b.p.materialNames); // an empty file still names them
  }
  EXPECT_EQ(total, b.p.owned);
  EXPECT_EQ(empty, 2u);
}

TEST(CellPartition, OneCellThickSlab) {
  // A 2D row of 30 cells, one cell high, and a 3D slab one cell thick: the parts are runs of
  // cells along the slab, balanced within one cell.
  const Block<2> row = block<2>({60, 2}, 0.125);
  const OccupiedCells<2> cells = occupiedCells(row.grid, row.p, KindWeights{});
  ASSERT_EQ(cells.cell.size(), 30u);
  const std::vector<int> owner =
      partitionCells(cells, 4, PartitionMethod::RecursiveCoordinateBisection);
  expectEveryCellOnce(cells, owner, 4);
  int changes = 0;
  for (std::size_t k = 1; k < owner.size(); ++k)
    changes += owner[k] != owner[k - 1];
  EXPECT_EQ(changes, 3); // four runs
  for (int part = 0; part < 4; ++part) {
    const auto n = std::count(owner.begin(), owner.end(), part);
    EXPECT_GE(n, 7);
    EXPECT_LE(n, 8);
  }

  const Block<3> slab = block<3>({20, 12, 2}, 0.125);
  const OccupiedCells<3> cells3 = occupiedCells(slab.grid, slab.p, KindWeights{});
  ASSERT_EQ(cells3.cell.size(), 10u * 6u);
  const std::vector<int> owner3 =
      partitionCells(cells3, 3, PartitionMethod::HilbertSpaceFillingCurve);
  expectEveryCellOnce(cells3, owner3, 3);
  for (int part = 0; part < 3; ++part) {
    EXPECT_GE(std::count(owner3.begin(), owner3.end(), part), 18);
    EXPECT_LE(std::count(owner3.begin(), owner3.end(), part), 22);
  }
}

TEST(CellPartition, OnePartNeedsNoZoltanAndParticlesOutsideAreNamed) {
  Block<2> b = block<2>({4, 4}, 0.125);
  const OccupiedCells<2> cells = occupiedCells(b.grid, b.p, KindWeights{});
  const std::vector<int> owner =
      partitionCells(cells, 1, PartitionMethod::RecursiveCoordinateBisection);
  EXPECT_EQ(owner, std::vector<int>(cells.cell.size(), 0));
  EXPECT_THROW(partitionCells(cells, 0, PartitionMethod::RecursiveCoordinateBisection), InputError);
  b.p.position[5] = Vec<2>(7.0, 0.125);
  try {
    occupiedCells(b.grid, b.p, KindWeights{});
    ADD_FAILURE() << "a particle outside the domain was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particle id 5"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace sph
