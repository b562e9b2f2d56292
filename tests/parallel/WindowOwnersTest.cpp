#include "parallel/WindowOwners.hpp"

#include "parallel/CellBlock.hpp"
#include "parallel/CellOwners.hpp"
#include "parallel/RankReductions.hpp"

#include <gtest/gtest.h>

#include <random>

namespace sph {
namespace {

// A random scene: occupied cells in clusters (so that some ranks are far apart and some meet),
// each with a random owner, passed by a random rank and some by two (a restart's cell: the
// lowest passer decides).
template <int Dim>
struct Scene {
  CellList<Dim> grid;
  int ranks = 0;
  std::vector<std::vector<std::uint32_t>> cells; // by passing rank
  std::vector<std::vector<int>> ownerOfCell;     // parallel
  std::vector<CellBox<Dim>> destinations;        // by rank: a random box
};

template <int Dim>
Scene<Dim> randomScene(unsigned seed, int ranks) {
  std::mt19937 rng(seed);
  Scene<Dim> s;
  s.ranks = ranks;
  Vec<Dim> hi;
  for (int d = 0; d < Dim; ++d)
    hi[d] = static_cast<double>(std::uniform_int_distribution<int>(Dim == 2 ? 8 : 5, 30)(rng));
  s.grid.setup(Vec<Dim>::Zero(), hi, 1.0);
  const std::array<int, Dim>& dims = s.grid.gridDims();
  s.cells.resize(static_cast<std::size_t>(ranks));
  s.ownerOfCell.resize(static_cast<std::size_t>(ranks));
  std::uniform_int_distribution<int> rank(0, ranks - 1);
  std::vector<char> passed(s.grid.globalCellCount() * static_cast<std::size_t>(ranks), 0);
  const int clusters = std::uniform_int_distribution<int>(1, 2 * ranks)(rng);
  for (int k = 0; k < clusters; ++k) {
    std::array<int, Dim> centre;
    for (int d = 0; d < Dim; ++d)
      centre[d] = std::uniform_int_distribution<int>(0, dims[d] - 1)(rng);
    const int owner = rank(rng), n = std::uniform_int_distribution<int>(1, 40)(rng);
    for (int j = 0; j < n; ++j) {
      std::uint32_t c = 0, stride = 1;
      for (int d = 0; d < Dim; ++d) {
        const int kd =
            std::clamp(centre[d] + std::uniform_int_distribution<int>(-3, 3)(rng), 0, dims[d] - 1);
        c += static_cast<std::uint32_t>(kd) * stride;
        stride *= static_cast<std::uint32_t>(dims[d]);
      }
      const int passers = std::uniform_int_distribution<int>(0, 9)(rng) == 0 ? 2 : 1;
      for (int q = 0; q < passers; ++q) {
        const int by = rank(rng);
        char& seen = passed[c * static_cast<std::size_t>(ranks) + static_cast<std::size_t>(by)];
        if (seen) continue;
        seen = 1;
        s.cells[static_cast<std::size_t>(by)].push_back(c);
        s.ownerOfCell[static_cast<std::size_t>(by)].push_back(
            q == 0 ? owner : rank(rng)); // a second passer may name another owner
      }
    }
  }
  for (int r = 0; r < ranks; ++r) {
    CellBox<Dim> box;
    if (std::uniform_int_distribution<int>(0, 4)(rng) > 0)
      for (int j = 0; j < 2; ++j) {
        std::array<int, Dim> k;
        for (int d = 0; d < Dim; ++d)
          k[d] = std::uniform_int_distribution<int>(0, dims[d] - 1)(rng);
        box.add(k);
      }
    s.destinations.push_back(box);
  }
  return s;
}

// The whole map as cellOwnersOfRanks builds it, without MPI: the pairs by rank, the lowest
// passer's first.
template <int Dim>
std::vector<int> wholeMap(const Scene<Dim>& s, int rings) {
  std::vector<int> owner(s.grid.globalCellCount(), -1);
  for (int r = s.ranks - 1; r >= 0; --r)
    for (std::size_t k = s.cells[r].size(); k-- > 0;)
      owner[s.cells[r][k]] = s.ownerOfCell[r][k];
  growCellOwners<Dim>(s.grid.gridDims(), owner, rings);
  return owner;
}

// Rank me's part as windowOwnersOfRanks builds it, the exchange done here.
template <int Dim>
WindowOwners<Dim> partOfRank(const Scene<Dim>& s, int me, int rings) {
  const std::array<int, Dim>& dims = s.grid.gridDims();
  CellBox<Dim> occupied;
  for (int r = 0; r < s.ranks; ++r)
    for (std::size_t k = 0; k < s.cells[r].size(); ++k)
      if (s.ownerOfCell[r][k] == me) occupied.add(cellCoords<Dim>(dims, s.cells[r][k]));
  const NeededBoxes<Dim> needed = neededBoxes<Dim>(dims, occupied, s.destinations[me], rings);
  std::vector<int> pairs;
  for (int r = 0; r < s.ranks; ++r)
    for (std::size_t k = 0; k < s.cells[r].size(); ++k)
      if (needed.need(cellCoords<Dim>(dims, s.cells[r][k]))) {
        pairs.push_back(static_cast<int>(s.cells[r][k]));
        pairs.push_back(s.ownerOfCell[r][k]);
      }
  return windowOwnersOfPairs<Dim>(s.grid, pairs, occupied, s.destinations[me], rings, me);
}

template <int Dim>
void expectThePartsOfTheWholeMap(const WindowOwners<Dim>& part, const std::vector<int>& whole,
                                 const CellList<Dim>& window, const CellBox<Dim>& destinations,
                                 const std::string& what) {
  EXPECT_EQ(part.window.windowFirst(), window.windowFirst()) << what;
  EXPECT_EQ(part.window.dims(), window.dims()) << what;
  EXPECT_EQ(part.owner, ownersInWindow<Dim>(whole, window)) << what;
  const CellBox<Dim> got = boxOfWindow<Dim>(part.destinations);
  EXPECT_EQ(got.empty(), destinations.empty()) << what;
  if (!destinations.empty()) {
    EXPECT_EQ(got.lo, destinations.lo) << what;
    EXPECT_EQ(got.hi, destinations.hi) << what;
  }
  EXPECT_EQ(part.destinationOwner, ownersInWindow<Dim>(whole, part.destinations)) << what;
}

// Reference: the whole map's build (cellOwnersOfRanks' rule, growCellOwners over the whole
// grid, rankWindows, ownersInWindow); tolerance: none, the owners and windows equal.
template <int Dim>
void checkRandomScenes(unsigned seeds) {
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const int ranks = 1 + static_cast<int>(seed % 5);
    const Scene<Dim> s = randomScene<Dim>(seed, ranks);
    for (const int rings : {kOwnerMarginRings, kOwnerMarginRings + 1}) {
      const std::vector<int> whole = wholeMap<Dim>(s, rings);
      const std::vector<CellList<Dim>> windows = rankWindows<Dim>(s.grid, whole, ranks);
      for (int me = 0; me < ranks; ++me)
        expectThePartsOfTheWholeMap<Dim>(
            partOfRank<Dim>(s, me, rings), whole, windows[me], s.destinations[me],
            "seed " + std::to_string(seed) + ", rings " + std::to_string(rings) + ", rank " +
                std::to_string(me));
    }
  }
}

TEST(WindowOwners, EqualTheWholeMapsOnRandomScenesIn2D) {
  checkRandomScenes<2>(60);
}
TEST(WindowOwners, EqualTheWholeMapsOnRandomScenesIn3D) {
  checkRandomScenes<3>(30);
}

// On one rank the collective build equals the whole map's.
TEST(WindowOwners, OneRankEqualsTheWholeMap) {
  if (worldRanks() != 1) GTEST_SKIP() << "one rank";
  const Scene<3> s = randomScene<3>(7, 1);
  const std::vector<int> whole = wholeMap<3>(s, kOwnerMarginRings);
  const WindowOwners<3> part = windowOwnersOfRanks<3>(s.grid, s.cells[0], s.ownerOfCell[0],
                                                      kOwnerMarginRings, s.destinations[0]);
  expectThePartsOfTheWholeMap<3>(part, whole, rankWindows<3>(s.grid, whole, 1)[0],
                                 s.destinations[0], "one rank");
}

// Run on two ranks by tests/cases/parallelSolve.sh (mpirun -np 2 parallelTests
// --gtest_filter='TwoRanks*'); skipped on one. Every rank draws the same scenes of two ranks,
// passes its own cells, and its part equals the whole map's (cellOwnersOfRanks, the gather).
TEST(TwoRanksWindowOwners, EqualTheWholeMapsOnRandomScenes) {
  if (worldRanks() != 2) GTEST_SKIP() << "needs 2 ranks";
  const int me = worldRank();
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Scene<2> s2 = randomScene<2>(seed, 2);
    const Scene<3> s3 = randomScene<3>(seed, 2);
    for (const int rings : {kOwnerMarginRings, kOwnerMarginRings + 1}) {
      const std::string what = "seed " + std::to_string(seed) + ", rings " + std::to_string(rings);
      const std::vector<int> whole2 =
          cellOwnersOfRanks<2>(s2.grid, s2.cells[me], s2.ownerOfCell[me], rings);
      EXPECT_EQ(whole2, wholeMap<2>(s2, rings)) << what;
      expectThePartsOfTheWholeMap<2>(
          windowOwnersOfRanks<2>(s2.grid, s2.cells[me], s2.ownerOfCell[me], rings,
                                 s2.destinations[me]),
          whole2, rankWindows<2>(s2.grid, whole2, 2)[me], s2.destinations[me], "2D " + what);
      const std::vector<int> whole3 =
          cellOwnersOfRanks<3>(s3.grid, s3.cells[me], s3.ownerOfCell[me], rings);
      expectThePartsOfTheWholeMap<3>(
          windowOwnersOfRanks<3>(s3.grid, s3.cells[me], s3.ownerOfCell[me], rings,
                                 s3.destinations[me]),
          whole3, rankWindows<3>(s3.grid, whole3, 2)[me], s3.destinations[me], "3D " + what);
    }
  }
}

} // namespace
} // namespace sph
