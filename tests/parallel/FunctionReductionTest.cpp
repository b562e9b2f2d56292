#include "parallel/FunctionReduction.hpp"

#include "parallel/RankReductions.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace sph {
namespace {

// Hooks that only gather: the set given back is the one prepared, as rank 0 would merge it.
struct GatherOnlyHooks final : ParallelHooks<2> {
  ParticleSet<2> gathered;
  std::size_t caseParticles = 0;
  void migrate(ParticleSet<2>&, IntegratorState<2>&, std::vector<VecD>*, IntegratorType,
               CellList<2>&, long, double) override {}
  void buildHalo(ParticleSet<2>&, CellList<2>&) override {}
  void refreshHalo(ParticleSet<2>&) override {}
  void refreshWalls(ParticleSet<2>&, const WallIndex&, std::vector<VecD>&,
                    std::vector<VecD>&) override {}
  void refreshWaterAtSoil(WaterAtSoil&, const SoilIndex&) override {}
  void refreshPorosity(ParticleSet<2>&, std::vector<double>&) override {}
  void reduceStep(StepChoice&) override {}
  bool anyRank(bool local) override { return local; }
  int largestOverRanks(int local) override { return local; }
  FirstRankSample<2> gatherToFirstRank(const ParticleSet<2>&,
                                       const ParticleSelection<2>&) override {
    return {gathered, caseParticles};
  }
  RunReduction<2>& functionReduction() override { return reduction; }
  FunctionReduction<2> reduction{*this};
};

// On one rank (this test's) the reductions give their input back over MPI (int64 sums, double
// maxima), rank 0 writes, the gathers' particles are counted for the log until taken, and the
// nearby particles are this rank's own.
TEST(FunctionReductionTest, OneRanksReductionsAndGatheredCounts) {
  ASSERT_EQ(worldRanks(), 1);
  GatherOnlyHooks hooks;
  RunReduction<2>& r = hooks.functionReduction();
  EXPECT_TRUE(r.writes());
  std::vector<std::int64_t> sums{1, -(std::int64_t{1} << 62), 3};
  r.sum(sums);
  EXPECT_EQ(sums, (std::vector<std::int64_t>{1, -(std::int64_t{1} << 62), 3}));
  std::vector<double> maxima{-std::numeric_limits<double>::infinity(), 0.1, -2.5};
  r.largest(maxima);
  EXPECT_EQ(maxima[1], 0.1);
  r.least(maxima);
  EXPECT_EQ(maxima[2], -2.5);
  hooks.gathered.resize(7);
  hooks.gathered.owned = 7;
  hooks.caseParticles = 40;
  ParticleSet<2> owned;
  EXPECT_EQ(&r.gather(owned, ParticleSelection<2>::all()), &hooks.gathered);
  r.gather(owned, ParticleSelection<2>::all());
  EXPECT_EQ(r.takeGathered(40), (std::pair<std::size_t, std::size_t>{14, 40}));
  EXPECT_EQ(r.takeGathered(40), (std::pair<std::size_t, std::size_t>{0, 40}));
  // withNearby: this rank's particles of the selection, and no copy on one rank.
  owned.resize(3);
  owned.owned = 3;
  const NearbyParticles<2> near = r.withNearby(owned, ParticleSelection<2>::all(), 1.0);
  EXPECT_EQ(near.own, 3u);
  EXPECT_EQ(near.particles.owned, 3u);
  EXPECT_EQ(r.takeNearby(), 0u);
  EXPECT_GE(hooks.reduction.seconds(), 0.0);
}

} // namespace
} // namespace sph
