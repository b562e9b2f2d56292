#include "probes/EnergyBudget.hpp"

#include "probes/ProbeFixture.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

// Two water particles, a soil particle and a wall particle with known masses, velocities and
// heights, under g = (0 -10): each phase's kinetic and potential energy, the totals, and the
// change since the first sample after the water has fallen and the soil has sped up.
TEST(EnergyBudget, SumsEachPhasesKineticAndPotentialEnergy) {
  ParticleSet<2> p;
  p.materialNames = {"water", "wall:tank", "sand"};
  p.resize(4);
  p.owned = 4;
  const std::uint16_t material[] = {0, 0, 2, 1};
  const Role role[] = {Role::Water, Role::Water, Role::Soil, Role::Wall};
  const double mass[] = {2.0, 3.0, 4.0, 100.0};
  const Vec<2> x[] = {{0.0, 1.0}, {5.0, 2.0}, {1.0, 0.5}, {0.0, -1.0}};
  const Vec<2> v[] = {{1.0, 0.0}, {0.0, -2.0}, {3.0, 4.0}, {9.0, 9.0}};
  for (std::size_t i = 0; i < 4; ++i) {
    p.material[i] = material[i];
    p.role[i] = role[i];
    p.mass[i] = mass[i];
    p.density[i] = 1000.0;
    p.position[i] = x[i];
    p.velocity[i] = v[i];
    p.id[i] = i;
  }
  const auto dir = test::freshFolder("energy");
  test::writeText(dir / "constant/g", "g (0 -10);\n");
  const Dictionary d = Dictionary::fromString("type energy;");
  EnergyBudget<2> probe("energy", d, test::contextIn(dir));
  d.checkUnknownKeys();
  probe.sample(test::viewOf(p, 0.1, 0.0));
  p.position[0].y() = 0.0;           // the first water particle falls 1 m ...
  p.velocity[0] = Vec<2>(0.0, -2.0); // ... and moves at 2 m/s
  p.velocity[2] = Vec<2>(6.0, 8.0);  // the soil speeds up
  probe.sample(test::viewOf(p, 0.1, 0.5));
  probe.end();
  const auto rows = readProbeFile(dir / "postProcessing/energy/0/energy.dat");
  ASSERT_EQ(rows.size(), 2u);
  // Time, kinetic_water potential_water kinetic_sand potential_sand, kinetic potential total change
  ASSERT_EQ(rows[0].size(), 9u);
  EXPECT_DOUBLE_EQ(rows[0][1], 0.5 * 2 * 1 + 0.5 * 3 * 4);   // 7
  EXPECT_DOUBLE_EQ(rows[0][2], 2 * 10 * 1.0 + 3 * 10 * 2.0); // 80
  EXPECT_DOUBLE_EQ(rows[0][3], 0.5 * 4 * 25);                // 50
  EXPECT_DOUBLE_EQ(rows[0][4], 4 * 10 * 0.5);                // 20
  EXPECT_DOUBLE_EQ(rows[0][5], 57.0);
  EXPECT_DOUBLE_EQ(rows[0][6], 100.0);
  EXPECT_DOUBLE_EQ(rows[0][7], 157.0);
  EXPECT_DOUBLE_EQ(rows[0][8], 0.0);
  EXPECT_DOUBLE_EQ(rows[1][1], 0.5 * 2 * 4 + 0.5 * 3 * 4); // 10
  EXPECT_DOUBLE_EQ(rows[1][2], 60.0);
  EXPECT_DOUBLE_EQ(rows[1][3], 200.0);
  EXPECT_DOUBLE_EQ(rows[1][7], 10 + 60 + 200 + 20);
  EXPECT_DOUBLE_EQ(rows[1][8], 290.0 - 157.0);
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace sph
