#include "generate/ParticleGenerator.hpp"

#include "GenerateFixture.hpp"
#include "materials/MaterialTable.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace sph;
using sph::test::GenerateCase;

namespace {

const double dp = 0.02, r = std::sqrt(0.5);

/// cases/hellerSlide2D's junction, small: a 45 degree ramp (`ramp`, fixed) from the shoreline
/// (0, 0.3) up to q = 0.3 m along it, and a slide 0.2 m long and 0.06 m thick in a box (floor
/// and back plate `box`, front `flap`) whose floor's front is at q = 0.6 m. The box's velocity
/// table takes it `travel` m down the ramp in 0.2 s, to rest; the flap lifts off the ramp.
struct Junction {
  std::vector<Vec<2>> box, flap, ramp;
};

Junction generateJunction(const std::string& name, double travel, bool boxMoves = true) {
  const GenerateCase c(name);
  auto point = [](int tag, double q, double off) {
    return "Point(" + std::to_string(tag) + ") = {" + std::to_string(-q * r + off * r) + ", " +
           std::to_string(0.3 + q * r + off * r) + ", 0};\n";
  };
  const std::string geo = point(1, 0.3, 0) + point(2, 0, 0) + point(11, 0.6, 0) +
                          point(12, 0.8, 0) + point(13, 0.8, 0.06) + point(14, 0.6, 0.06) +
                          "Line(1) = {1, 2};\nLine(7) = {12, 11};\nLine(8) = {12, 13};\n"
                          "Line(10) = {13, 14};\nLine(11) = {14, 11};\n"
                          "Curve Loop(1) = {7, -11, -10, -8};\nPlane Surface(1) = {1};\n"
                          "Physical Surface(\"slide\") = {1};\nPhysical Curve(\"ramp\") = {1};\n"
                          "Physical Curve(\"box\") = {7, 8};\nPhysical Curve(\"flap\") = {11};\n";
  const double v = travel / 0.1 * r; // the velocity's components at its peak, t = 0.1 s
  c.write("box.dat", "0 0 0\n0.1 " + std::to_string(v) + " " + std::to_string(-v) + "\n0.2 0 0\n");
  c.write("flap.dat", "0 0 0\n1 0.5 0.5\n");
  const std::string boxMotion =
      boxMoves ? "motion { type table; file \"box.dat\"; quantity velocity; }" : "";
  const std::string dict = "geometry \"geometry/case.geo\"; dp " + std::to_string(dp) +
                           "; dimension 2;\nregions { slide { material sand; }\n"
                           "ramp { wall ramp; layers 3; }\nbox { wall box; layers 3; " +
                           boxMotion +
                           " }\nflap { wall flap; layers 3; motion { type table; file "
                           "\"flap.dat\"; } } }\n";
  const auto g = c.generate<2>(geo, dict);
  const MaterialTable materials =
      MaterialTable::fromDictionary(Dictionary::fromString(sph::test::generateMaterials, "m"));
  const std::vector<std::string> names = particleMaterialNames(c.settings(dict), materials);
  Junction j;
  const ParticleSet<2>& p = g.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::string& m = names[p.material[i]];
    if (m == "wall:box") j.box.push_back(p.position[i]);
    if (m == "wall:flap") j.flap.push_back(p.position[i]);
    if (m == "wall:ramp") j.ramp.push_back(p.position[i]);
  }
  return j;
}

double nearest(const Vec<2>& q, const std::vector<Vec<2>>& a, const std::vector<Vec<2>>& b) {
  double d = 1e300;
  for (const auto* set : {&a, &b})
    for (const Vec<2>& w : *set)
      d = std::min(d, (w - q).norm());
  return d;
}

} // namespace

// The box brakes with its floor's front where the ramp starts (q = 0.3 m): the floor's layers
// past its corner with the flap (up to the bisector) would lie on the ramp's first samples
// (5e-8 m apart here, 0.002 dp in cases/hellerSlide2D, where its slide lifted over them). The
// ramp's samples where the box comes to rest are dropped: at rest the two are one wall.
TEST(GenerateMovingWalls, BrakedBoxFloorContinuesTheRampWithoutDoubledPoints) {
  const Junction j = generateJunction("braked", 0.3);
  const Vec<2> down(r, -r), along(-r, r), normal(r, r), corner(-0.6 * r, 0.3 + 0.6 * r);
  std::vector<Vec<2>> braked;
  for (const Vec<2>& x : j.box)
    braked.push_back(x + 0.3 * down);
  double closest = 1e300;
  for (const Vec<2>& b : braked)
    closest = std::min(closest, nearest(b, j.ramp, {}));
  EXPECT_GT(closest, 0.9 * dp); // the layers' spacing: 1.0 dp
  double worst = 0;
  for (double q = 0.3 - 3 * dp; q <= 0.3 + 3 * dp; q += 0.25 * dp)
    for (double d = 0.25 * dp; d <= 2.4 * dp; d += 0.25 * dp) {
      const Vec<2> x = Vec<2>(0, 0.3) + q * along - d * normal;
      worst = std::max(worst, nearest(x, braked, j.ramp));
    }
  EXPECT_LE(worst, 0.75 * dp);
  // In the box, before the motion, the floor's and the flap's layers fill the convex corner
  // outside both (the quadrant below the floor and ahead of the flap), each up to the bisector.
  for (const Vec<2>& f : j.flap) // and no flap particle on a floor particle
    EXPECT_GT(nearest(f, j.box, {}), 0.9 * dp);
}

// The rule holds only where a moving wall comes to rest on a fixed one: a box that stops short
// of the ramp or a fixed box leave the ramp whole; the braked box takes the ramp's first
// samples under its corner layers (3 layers up to the bisector, the tie the floor's: 6), one
// that overruns the ramp's end by 0.1 m those under its floor too (5 more samples a layer).
TEST(GenerateMovingWalls, ABoxThatRestsOffTheRampLeavesTheRampWhole) {
  const Junction fixed = generateJunction("fixedbox", 0.3, false);
  const Junction shortStop = generateJunction("shortstop", 0.2);
  const Junction braked = generateJunction("brakedcount", 0.3);
  const Junction overrun = generateJunction("overrun", 0.4);
  EXPECT_EQ(fixed.ramp.size(), 3u * 15u); // 0.3 m at dp 0.02, 3 layers, its ends free
  EXPECT_EQ(shortStop.ramp.size(), fixed.ramp.size());
  EXPECT_EQ(braked.box.size(), fixed.box.size());
  EXPECT_EQ(braked.flap.size(), fixed.flap.size());
  EXPECT_EQ(fixed.ramp.size() - braked.ramp.size(), 6u);
  EXPECT_EQ(fixed.ramp.size() - overrun.ramp.size(), 6u + 3u * 5u);
}

// A piston wavemaker (cases/solitaryWave2D) pushes 0.2 m along a fixed floor: its corner layers
// below the floor slide through the floor's on the way, so it takes none of them at rest (a hole
// in the floor's top layer would stand under the water until the piston arrived).
TEST(GenerateMovingWalls, APistonSlidingThroughTheFloorLeavesItWhole) {
  auto floorCount = [](const std::string& name, const std::string& motion) {
    const GenerateCase c(name);
    c.write("piston.dat", "0 0 0\n1 0.2 0\n");
    const std::string geo = sph::test::geoRectangle("water", 0, 0, 1.0, 0.3) +
                            "Physical Curve(\"floor\") = {1};\nPhysical Curve(\"piston\") = {4};\n";
    const auto g = c.generate<2>(geo, "geometry \"geometry/case.geo\"; dp 0.02; dimension 2;\n"
                                      "regions { water { material water; } floor { wall floor; "
                                      "layers 3; } piston { wall piston; layers 3; " +
                                          motion + " } }\n");
    std::size_t n = 0;
    for (std::size_t i = 0; i < g.particles.size(); ++i)
      n += g.particles.material[i] == 2; // wall:floor, after the materials water and sand
    return n;
  };
  const std::size_t still = floorCount("pistonstill", "");
  EXPECT_EQ(floorCount("pistonmoves", "motion { type table; file \"piston.dat\"; }"), still);
  EXPECT_EQ(still, 3u * 50u + 6u); // 50 samples a layer and its corner part past the piston
}
