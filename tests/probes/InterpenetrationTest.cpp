#include "probes/Interpenetration.hpp"

#include "probes/ProbeFixture.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

// Water on soil, each block 20 x 10 particles, the interface flat at y = 0.2 m: nobody is
// inside the other phase, not even the rows along the interface. Then two water particles are
// moved five spacings deep into the soil and one soil particle five spacings into the water
// (their new neighbours, with one particle of the other phase each, stay outside).
TEST(Interpenetration, CountsTheParticlesInsideTheOtherPhase) {
  const double dp = 0.02;
  ParticleSet<2> p;
  p.materialNames = {"water", "sand", "wall:tank"};
  test::addBlock<2>(p, 1, Role::Soil, {0, 0}, {1, 0}, {0, 1}, 20, 10, dp, 2000);
  test::addBlock<2>(p, 0, Role::Water, {0, 0.2}, {1, 0}, {0, 1}, 20, 10, dp, 1000);
  test::addBlock<2>(p, 2, Role::Wall, {0, -0.06}, {1, 0}, {0, 1}, 20, 3, dp, 1000);
  const auto dir = test::freshFolder("interpenetration");
  const Dictionary d =
      Dictionary::fromString("type interpenetration; phases (water soil); interval 0;");
  Interpenetration<2> probe("mixing", d, test::contextIn(dir));
  d.checkUnknownKeys();
  probe.sample(test::viewOf(p, dp, 0.0));
  // Water particles 210 and 215 (the first water row, x = 0.21 and 0.31 m) into the soil,
  // soil particle 193 (its top row, x = 0.27 m) into the water.
  for (std::size_t i : {210u, 215u})
    p.position[i].y() -= 6 * dp;
  p.position[193].y() += 6 * dp;
  probe.sample(test::viewOf(p, dp, 0.1));
  probe.end();
  const auto rows = readProbeFile(dir / "postProcessing/mixing/0/fraction.dat");
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[0].size(), 5u); // Time water_in_soil soil_in_water and the two counts
  EXPECT_EQ(rows[0][1], 0.0);
  EXPECT_EQ(rows[0][2], 0.0);
  EXPECT_EQ(rows[1][3], 2.0);
  EXPECT_EQ(rows[1][4], 1.0);
  EXPECT_DOUBLE_EQ(rows[1][1], 2.0 / 200.0);
  EXPECT_DOUBLE_EQ(rows[1][2], 1.0 / 200.0);
  std::filesystem::remove_all(dir);
}

TEST(Interpenetration, NeedsTwoDifferentPhases) {
  const auto dir = test::freshFolder("interpenetrationBad");
  for (const char* phases : {"(water)", "(water water)", "(water soil sand)"}) {
    const Dictionary d =
        Dictionary::fromString(std::string("type interpenetration; phases ") + phases + ";");
    EXPECT_THROW(Interpenetration<2>("mixing", d, test::contextIn(dir)), InputError) << phases;
  }
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace sph
