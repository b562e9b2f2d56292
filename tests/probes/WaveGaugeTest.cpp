#include "probes/WaveGauge.hpp"

#include "probes/ProbeFixture.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

// Still water of depth H on a wall: the surface lies at H (the top particles at H - dp/2).
ParticleSet<2> stillWater2D(double dp, int nx, int ny) {
  ParticleSet<2> p;
  p.materialNames = {"water", "wall:tank"};
  test::addBlock<2>(p, 0, Role::Water, {0, 0}, {1, 0}, {0, 1}, nx, ny, dp, 1000);
  test::addBlock<2>(p, 1, Role::Wall, {-3 * dp, -3 * dp}, {1, 0}, {0, 1}, nx + 6, 3, dp, 1000);
  return p;
}

TEST(WaveGauge, FlatStillWaterSurfaceWithinATenthOfDp2D) {
  const double dp = 0.02;
  const ParticleSet<2> p = stillWater2D(dp, 60, 25); // H = 0.5
  const auto dir = test::freshFolder("waveGauge2D");
  for (KernelType k : {KernelType::CubicSpline, KernelType::WendlandC2})
    for (double hFactor : {1.2, 1.5, 2.0}) {
      const Dictionary d =
          Dictionary::fromString("type waveGauge; phase water; locations (0.3 (0.6 0) 2.0);");
      WaveGauge<2> g("gauges", d, test::contextIn(dir));
      d.checkUnknownKeys();
      const auto eta = g.surfaceElevations(test::viewOf(p, dp, 0, hFactor, k));
      EXPECT_NEAR(eta[0], 0.5, dp / 10) << "hFactor " << hFactor;
      EXPECT_NEAR(eta[1], 0.5, dp / 10) << "hFactor " << hFactor;
      EXPECT_TRUE(std::isnan(eta[2])) << "a dry gauge"; // beyond the water
    }
  std::filesystem::remove_all(dir);
}

TEST(WaveGauge, FlatStillWaterSurfaceWithinATenthOfDp3D) {
  const double dp = 0.05;
  ParticleSet<3> p;
  p.materialNames = {"water"};
  test::addBlock<3>(p, 0, Role::Water, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 14, 12, dp, 1000, 8);
  const auto dir = test::freshFolder("waveGauge3D");
  const Dictionary d = Dictionary::fromString(
      "type waveGauge; phase water; locations ((0.35 0.3) (0.3 0.25 7)); stillWaterLevel 0.4;");
  WaveGauge<3> g("gauges", d, test::contextIn(dir));
  g.sample(test::viewOf(p, dp, 0.25));
  const auto rows = readProbeFile(dir / "postProcessing/gauges/0/eta.dat");
  ASSERT_EQ(rows.size(), 1u);
  ASSERT_EQ(rows[0].size(), 3u);
  EXPECT_EQ(rows[0][0], 0.25);
  EXPECT_NEAR(rows[0][1], 0.0, dp / 10); // H = 8 dp = 0.4, minus stillWaterLevel
  EXPECT_NEAR(rows[0][2], 0.0, dp / 10);
  std::filesystem::remove_all(dir);
}

TEST(WaveGauge, FollowsATiltedSurface) {
  // A sloping surface y = 0.3 + 0.1 x, cut from a lattice: within about dp/4 of the line.
  const double dp = 0.01;
  ParticleSet<2> p;
  p.materialNames = {"water"};
  ParticleSet<2> block;
  block.materialNames = p.materialNames;
  test::addBlock<2>(block, 0, Role::Water, {0, 0}, {1, 0}, {0, 1}, 100, 50, dp, 1000);
  for (std::size_t i = 0; i < block.size(); ++i)
    if (block.position[i][1] < 0.3 + 0.1 * block.position[i][0]) {
      const std::size_t n = p.size();
      p.resize(n + 1);
      p.position[n] = block.position[i];
      p.mass[n] = block.mass[i];
      p.density[n] = block.density[i];
    }
  p.owned = p.size();
  const Dictionary d = Dictionary::fromString("type waveGauge; phase water; locations (0.4 0.7);");
  WaveGauge<2> g("g", d, test::contextIn("/tmp"));
  const auto eta = g.surfaceElevations(test::viewOf(p, dp));
  EXPECT_NEAR(eta[0], 0.34, dp / 4);
  EXPECT_NEAR(eta[1], 0.37, dp / 4);
}

TEST(WaveGauge, SheetAboveAnAirGapIsNotTheSurface) {
  // Still water 0.3 deep, and above it a sheet 4 dp thick from 0.42 to 0.5 (a jet or splash
  // over the gauges at x < 0.6): the surface is the water layer's.
  const double dp = 0.01;
  ParticleSet<2> p = stillWater2D(dp, 120, 30);
  test::addBlock<2>(p, 0, Role::Water, {0, 0.42}, {1, 0}, {0, 1}, 60, 8, dp, 1000);
  const Dictionary d = Dictionary::fromString("type waveGauge; phase water; locations (0.3 0.9);");
  WaveGauge<2> g("g", d, test::contextIn("/tmp"));
  for (double hFactor : {1.2, 2.0}) {
    const auto eta = g.surfaceElevations(test::viewOf(p, dp, 0, hFactor));
    EXPECT_NEAR(eta[0], 0.3, dp / 10) << "under the sheet, hFactor " << hFactor;
    EXPECT_NEAR(eta[1], 0.3, dp / 10) << "beside the sheet, hFactor " << hFactor;
  }
}

TEST(WaveGauge, GrainsInsideTheWaterColumnDoNotEndIt) {
  // A soil clump 0.1 to 0.2 high inside still water 0.3 deep (slide grains thrown up into it):
  // the water fraction drops there, but no air is between it and the surface.
  const double dp = 0.01;
  ParticleSet<2> p;
  p.materialNames = {"water", "sand"};
  ParticleSet<2> block;
  block.materialNames = p.materialNames;
  test::addBlock<2>(block, 0, Role::Water, {0, 0}, {1, 0}, {0, 1}, 60, 30, dp, 1000);
  for (std::size_t i = 0; i < block.size(); ++i) {
    const Vec<2>& x = block.position[i];
    const bool clump = x[0] > 0.2 && x[0] < 0.4 && x[1] > 0.1 && x[1] < 0.2;
    const std::size_t k = p.size();
    p.resize(k + 1);
    p.position[k] = x;
    p.material[k] = clump ? 1 : 0;
    p.role[k] = clump ? Role::Soil : Role::Water;
    p.density[k] = clump ? 2000 : 1000;
    p.mass[k] = p.density[k] * dp * dp;
  }
  p.owned = p.size();
  const Dictionary d = Dictionary::fromString("type waveGauge; phase water; locations (0.3);");
  WaveGauge<2> g("g", d, test::contextIn("/tmp"));
  EXPECT_NEAR(g.surfaceElevations(test::viewOf(p, dp))[0], 0.3, dp / 10);
}

TEST(WaveGauge, UnknownPhaseNamesTheKeyAndTheMaterials) {
  const ParticleSet<2> p = stillWater2D(0.05, 4, 4);
  const Dictionary d =
      Dictionary::fromString("type waveGauge; phase oil; locations (0.1);", "system/controlDict");
  WaveGauge<2> g("g", d, test::contextIn("/tmp"));
  try {
    g.surfaceElevations(test::viewOf(p, 0.05));
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("system/controlDict:1"), std::string::npos) << m;
    EXPECT_NE(m.find("materials: water"), std::string::npos) << m;
  }
}

} // namespace
} // namespace sph
