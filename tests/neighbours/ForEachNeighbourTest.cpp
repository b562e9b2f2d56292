#include "neighbours/ForEachNeighbour.hpp"
#include "neighbours/CellList.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace sph {
namespace {

// forEachNeighbourTwoAtATime against the pair-by-pair loop (forEachNeighbourCounted): the same
// neighbours with the same r^2, in the same order, in pairs only where both pass the test (the
// two-wide passes' bits rest on it). One particle in three fails the test, so that runs of pairs
// break at odd places.
TEST(ForEachNeighbour, TwoAtATimeKeepsTheNeighboursOrderAndPairing) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 1200;
  const double radius = 0.06, support2 = radius * radius;
  std::vector<Vec<2>> x(n);
  for (auto& xi : x)
    xi = Vec<2>(u(rng), u(rng));
  CellList<2> cells;
  cells.setup(Vec<2>::Zero(), Vec<2>::Ones(), radius);
  std::vector<std::uint32_t> order;
  ASSERT_EQ(cells.build(x, x.size(), order), x.size());
  std::vector<Vec<2>> sorted(n);
  for (int k = 0; k < n; ++k)
    sorted[k] = x[order[k]];
  const auto pass = [](std::uint32_t j) { return j % 3 != 0; };

  std::size_t pairs = 0, singles = 0;
  for (int i = 0; i < n; ++i) {
    struct Call {
      std::uint32_t j;
      double r2;
      bool two;
    };
    std::vector<Call> single, twoWide;
    std::size_t countSingle = 0, countTwo = 0;
    forEachNeighbourCounted<2>(cells, sorted.data(), sorted[i], support2, countSingle,
                               [&](std::uint32_t j, double r2) {
                                 single.push_back({j, r2, false});
                               });
    forEachNeighbourTwoAtATime<2>(
        cells, sorted.data(), sorted[i], support2, countTwo, pass,
        [&](std::uint32_t j0, std::uint32_t j1, const double* r2) {
          twoWide.push_back({j0, r2[0], true});
          twoWide.push_back({j1, r2[1], true});
          ++pairs;
        },
        [&](std::uint32_t j, double r2) {
          twoWide.push_back({j, r2, false});
          ++singles;
        });
    ASSERT_EQ(countTwo, countSingle);
    ASSERT_EQ(twoWide.size(), single.size());
    for (std::size_t q = 0; q < single.size(); ++q) {
      ASSERT_EQ(twoWide[q].j, single[q].j) << i << " " << q;
      ASSERT_EQ(twoWide[q].r2, single[q].r2) << i << " " << q;
      // A pair's two neighbours both pass the test.
      if (twoWide[q].two) {
        ASSERT_TRUE(pass(twoWide[q].j));
        ++q; // the pair's second
        ASSERT_TRUE(twoWide[q].two && pass(twoWide[q].j));
      }
    }
  }
  EXPECT_GT(pairs, 1000u);
  EXPECT_GT(singles, 1000u);
}

} // namespace
} // namespace sph
