#include "parallel/ParticleMigration.hpp"

#include "parallel/RankReductions.hpp"
#include "parallel/TwoRankGrid.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

// A 1 x 4 row of cells of size 1 over [0, 4] x [0, 1]: rank 0 owns x < 2, rank 1 the rest.
test::TwoRankGrid row() {
  return test::twoRankGrid(Vec<2>(4, 1));
}

TEST(ParticleMigrationTest, TheParticlesInAnotherRanksCellsLeaveInTheirOrder) {
  const test::TwoRankGrid r = row();
  const std::vector<Vec<2>> x{{0.5, 0.5}, {2.5, 0.5}, {1.5, 0.5}, {3.5, 0.2}, {2.1, 0.9}};
  std::vector<std::vector<std::uint32_t>> sendTo(2);
  std::vector<std::uint8_t> keep;
  EXPECT_EQ(selectLeavers<2>(r.grid, r.owner, x.data(), x.size(), 0, sendTo, keep), 3u);
  EXPECT_TRUE(sendTo[0].empty());
  EXPECT_EQ(sendTo[1], (std::vector<std::uint32_t>{1, 3, 4}));
  EXPECT_EQ(keep, (std::vector<std::uint8_t>{1, 0, 1, 0, 0}));
}

// With the particles that moved given, only they are tested: the others stay, wherever they
// lie (a particle still in its cell of the last sort lies in a cell of this rank).
TEST(ParticleMigrationTest, OnlyTheParticlesThatMovedAreTestedWhenGiven) {
  test::TwoRankGrid r = row();
  const std::vector<Vec<2>> x{{0.5, 0.5}, {2.5, 0.5}, {1.5, 0.5}, {3.5, 0.2}, {2.1, 0.9}};
  std::vector<std::vector<std::uint32_t>> sendTo(2);
  std::vector<std::uint8_t> keep;
  const std::vector<std::uint32_t> moved{0, 3, 4};
  EXPECT_EQ(selectLeavers<2>(r.grid, r.owner, x.data(), x.size(), 0, sendTo, keep, &moved), 2u);
  EXPECT_TRUE(sendTo[0].empty());
  EXPECT_EQ(sendTo[1], (std::vector<std::uint32_t>{3, 4}));
  EXPECT_EQ(keep, (std::vector<std::uint8_t>{1, 1, 1, 0, 0}));
}

// The merge of the kept particles with those received: by the cell of the last sort, and
// within a cell in the order they came, as the serial run's array has them.
TEST(ParticleMigrationTest, TheOrderByKeyIsStable) {
  const std::vector<std::uint32_t> key{3, 1, 3, 0, 1, 3};
  std::vector<std::uint32_t> count, order;
  stableOrderByKey(key, 4, count, order);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{3, 1, 4, 0, 2, 5}));
}

// On one rank nothing leaves: the migration keeps every particle, its fields and its order,
// and drops the halo beyond `owned`.
TEST(ParticleMigrationTest, OnOneRankEveryParticleStaysAndTheHaloGoes) {
  ASSERT_EQ(worldRanks(), 1);
  test::TwoRankGrid r = row();
  std::fill(r.owner.begin(), r.owner.end(), 0);
  ParticleSet<2> p;
  p.resize(5);
  for (std::size_t i = 0; i < 5; ++i) {
    p.position[i] = Vec<2>(0.3 + 0.7 * static_cast<double>(i), 0.5);
    p.id[i] = 10 + i;
  }
  p.owned = 3; // two halo copies
  IntegratorState<2> s;
  s.resize(5, false);
  for (std::size_t i = 0; i < 5; ++i)
    s.accel[i] = Vec<2>(static_cast<double>(i), 0);
  std::vector<std::uint32_t> key{1, 1, 2};
  ParticleMigration<2> migration;
  migration.migrate(p, s, nullptr, IntegratorType::Leapfrog, r.grid, r.owner, r.grid, 0, key);
  EXPECT_EQ(p.owned, 3u);
  EXPECT_EQ(p.size(), 3u);
  EXPECT_EQ(s.accel.size(), 3u);
  EXPECT_EQ(key.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(p.id[i], 10 + i);
    EXPECT_EQ(s.accel[i][0], static_cast<double>(i));
  }
  EXPECT_EQ(migration.sent(), 0u);
  EXPECT_EQ(migration.received(), 0u);
}

} // namespace
} // namespace sph
