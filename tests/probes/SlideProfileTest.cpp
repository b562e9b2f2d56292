#include "probes/SlideProfile.hpp"

#include "probes/ProbeFixture.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace sph {
namespace {

TEST(SlideProfile, TiltedSoilBlockHasItsThicknessNormalToTheSlope) {
  // A soil block of thickness T = 12 dp lying on a 30 degree slope from (0, 1).
  const double dp = 0.01, theta = std::numbers::pi / 6;
  const Vec<2> d(std::cos(theta), -std::sin(theta)), n(std::sin(theta), std::cos(theta));
  const Vec<2> origin(0, 1);
  ParticleSet<2> p;
  p.materialNames = {"sand", "water"};
  test::addBlock<2>(p, 0, Role::Soil, origin, d, n, 80, 12, dp, 2000);
  // Water above the soil must not count.
  test::addBlock<2>(p, 1, Role::Water, Vec<2>(origin + 12 * dp * n), d, n, 80, 10, dp, 1000);
  const auto dir = test::freshFolder("slide");
  const Dictionary dict = Dictionary::fromString(
      "type slideProfile; phase sand; slope { origin (0 1); direction (0.8660254037844387 -0.5); }"
      " positions (0.2 0.4 0.6 1.5);");
  SlideProfile<2> s("slide", dict, test::contextIn(dir));
  dict.checkUnknownKeys();
  EXPECT_NEAR((s.normal() - n).norm(), 0.0, 1e-12);
  for (double hFactor : {1.2, 1.6}) {
    const auto xi = s.thickness(test::viewOf(p, dp, 0, hFactor));
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(xi[k], 12 * dp, dp / 5) << "position " << k << ", hFactor " << hFactor;
    EXPECT_EQ(xi[3], 0.0) << "beyond the block";
  }
  // The front: the soil particle farthest down the slope, i.e. the block's lower end.
  p.velocity.assign(p.size(), Vec<2>::Zero());
  const std::size_t front = 79; // i = 79, j = 0 of the soil block (j = 0..11 tie along d)
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.role[i] == Role::Soil) p.velocity[i] = 2.0 * d;
  s.sample(test::viewOf(p, dp, 0.1));
  const auto rows = readProbeFile(dir / "postProcessing/slide/0/front.dat");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0][1], 79.5 * dp, 1e-12);
  EXPECT_NEAR(rows[0][2], 2.0, 1e-12);
  EXPECT_NEAR((Vec<2>(rows[0][3], rows[0][4]) - origin).dot(d), 79.5 * dp, 1e-9);
  EXPECT_NEAR(p.position[front].dot(d), Vec<2>(rows[0][3], rows[0][4]).dot(d), 1e-9);
  const auto thick = readProbeFile(dir / "postProcessing/slide/0/thickness.dat");
  ASSERT_EQ(thick.size(), 1u);
  EXPECT_EQ(thick[0].size(), 5u);
  std::filesystem::remove_all(dir);
}

// A 60 x 12 sand block on a 45 degree ramp through the shoreline (0, 0.3), moving down it at
// 2 m/s, its centroid 0.09 m up the ramp at t = 0: it crosses the shoreline at t = 0.045 s.
TEST(SlideProfile, ImpactOfABlockMovingDownARamp) {
  const double dp = 0.01, speed = 2.0;
  const Vec<2> origin(0, 0.3), d = Vec<2>(1, -1).normalized(), n = Vec<2>(1, 1).normalized();
  const auto dir = test::freshFolder("slideImpact");
  const Dictionary dict = Dictionary::fromString(
      "type slideProfile; phase sand; slope { origin (0 0.3); direction (1 -1); }"
      " positions (-0.5 0.1); impact yes;");
  SlideProfile<2> s("slide", dict, test::contextIn(dir));
  dict.checkUnknownKeys();
  for (int k = 0; k <= 5; ++k) {
    const double t = 0.02 * k;
    ParticleSet<2> p;
    p.materialNames = {"sand", "water"};
    const Vec<2> corner = origin + (-0.09 - 0.3 + speed * t) * d;
    test::addBlock<2>(p, 0, Role::Soil, corner, d, n, 60, 12, dp, 1720);
    p.velocity.assign(p.size(), Vec<2>(speed * d));
    s.sample(test::viewOf(p, dp, t));
  }
  s.end();
  const auto centroid = readProbeFile(dir / "postProcessing/slide/0/centroid.dat");
  ASSERT_EQ(centroid.size(), 6u);
  ASSERT_EQ(centroid[0].size(), 8u); // Time centroid x y centroidVelocity Ux Uy length
  // The files carry 10 significant digits.
  const Vec<2> c0 = origin - 0.09 * d + 6 * dp * n;
  EXPECT_NEAR(centroid[0][1], -0.09, 1e-9);
  EXPECT_NEAR(centroid[0][2], c0[0], 1e-9);
  EXPECT_NEAR(centroid[0][3], c0[1], 1e-9);
  EXPECT_NEAR(centroid[0][4], speed, 1e-9);
  EXPECT_NEAR(centroid[0][5], speed * d[0], 1e-9);
  EXPECT_NEAR(centroid[0][6], speed * d[1], 1e-9);
  // 2 % of 720 is 14.4: each end's column of 12 falls short, the next one reaches it.
  EXPECT_NEAR(centroid[0][7], 57 * dp, 1e-9);
  const auto front = readProbeFile(dir / "postProcessing/slide/0/front.dat");
  ASSERT_EQ(front[0].size(), 8u); // Time front frontVelocity x y bodyFront bodyX bodyY
  EXPECT_NEAR(front[0][1], -0.09 + 29.5 * dp, 1e-9);
  EXPECT_NEAR(front[0][5], -0.09 + 28.5 * dp, 1e-9);
  EXPECT_NEAR((Vec<2>(front[0][6], front[0][7]) - origin).dot(d), -0.09 + 28.5 * dp, 1e-9);
  const auto impact = readProbeFile(dir / "postProcessing/slide/0/impact.dat");
  ASSERT_EQ(impact.size(), 1u);
  ASSERT_EQ(impact[0].size(), 4u); // Time velocity thickness length
  EXPECT_NEAR(impact[0][0], 0.045, 1e-9);
  EXPECT_NEAR(impact[0][1], speed, 1e-9);
  EXPECT_NEAR(impact[0][2], 12 * dp, dp / 5); // at the shoreline, not among the positions
  EXPECT_NEAR(impact[0][3], 57 * dp, 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(SlideProfile, NoSlideParticlesGiveNanAndNoImpact) {
  const double dp = 0.02;
  ParticleSet<2> p;
  p.materialNames = {"sand", "water"};
  test::addBlock<2>(p, 1, Role::Water, {0, 0}, {1, 0}, {0, 1}, 20, 10, dp, 1000);
  p.velocity.assign(p.size(), Vec<2>::Zero());
  const auto dir = test::freshFolder("slideNone");
  const Dictionary dict = Dictionary::fromString(
      "type slideProfile; phase sand; slope { origin (0 0.3); direction (1 -1); }"
      " positions (0); impact yes;");
  SlideProfile<2> s("slide", dict, test::contextIn(dir));
  s.sample(test::viewOf(p, dp, 0.0));
  s.sample(test::viewOf(p, dp, 0.1));
  s.end();
  const auto folder = dir / "postProcessing/slide/0";
  for (const char* file : {"front.dat", "centroid.dat"}) {
    const std::vector<double> row = readProbeFile(folder / file)[1];
    for (std::size_t k = 1; k < row.size(); ++k)
      EXPECT_TRUE(std::isnan(row[k])) << file << " column " << k;
  }
  EXPECT_EQ(readProbeFile(folder / "thickness.dat")[1][1], 0.0);
  const auto impact = readProbeFile(folder / "impact.dat");
  ASSERT_EQ(impact.size(), 1u);
  EXPECT_TRUE(std::isnan(impact[0][0]));
  EXPECT_TRUE(std::isnan(impact[0][1]));
  EXPECT_EQ(impact[0][2], 0.0);
  std::filesystem::remove_all(dir);
}

TEST(SlideProfile, FrontMassFractionOutsideItsRangeIsAnInputError) {
  for (const char* f : {"-0.1", "0.5"}) {
    const Dictionary dict = Dictionary::fromString(
        std::string("type slideProfile; phase sand; slope { origin (0 0); direction (1 0); }"
                    " frontMassFraction ") +
        f + ";");
    EXPECT_THROW(SlideProfile<2>("s", dict, test::contextIn("/tmp")), InputError) << f;
  }
}

TEST(SlideProfile, TiltedSoilBlockIn3D) {
  const double dp = 0.02, theta = 0.4;
  const Vec<3> d(std::cos(theta), 0, -std::sin(theta)), n(std::sin(theta), 0, std::cos(theta));
  ParticleSet<3> p;
  p.materialNames = {"soil"};
  // a = d, b = n, c = a x b = -y: the block spans y in [-8 dp, 0].
  test::addBlock<3>(p, 0, Role::Soil, Vec<3>(0, 0, 1), d, n, 30, 8, dp, 2000, 8);
  const Dictionary dict = Dictionary::fromString(
      "type slideProfile; phase soil; slope { origin (0 -0.08 1); direction (" +
      std::to_string(d[0]) + " 0 " + std::to_string(d[2]) + "); } positions (0.3);");
  SlideProfile<3> s("slide", dict, test::contextIn("/tmp"));
  const auto xi = s.thickness(test::viewOf(p, dp));
  EXPECT_NEAR(xi[0], 8 * dp, dp / 5);
}

TEST(SlideProfile, NormalPointsUpIn3D) {
  const Vec<3> d = Vec<3>(1, 0, -1).normalized();
  const Vec<3> n = slopeNormal<3>(d);
  EXPECT_NEAR(n.dot(d), 0.0, 1e-12);
  EXPECT_GT(n[2], 0.0);
  EXPECT_NEAR(n[1], 0.0, 1e-12);
}

} // namespace
} // namespace sph
