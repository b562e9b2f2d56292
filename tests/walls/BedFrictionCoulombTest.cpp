// Coulomb bed friction for soil on a wall patch (lib/walls/BedFrictionCoulomb.hpp): the limit
// on one wall stress, then a soil block on an inclined frictional bed.
#include "walls/BedFrictionCoulomb.hpp"

#include "io/ParticleFile.hpp"
#include "solver/Simulation.hpp"
#include "support/TankCase.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>

namespace sph {
namespace {

constexpr double pi = std::numbers::pi;

const double tan20 = std::tan(20 * pi / 180);
const Vec<2> up(0, 1); // a horizontal bed: the tangential traction is P_xy

TEST(BedFrictionCoulomb, SlidingTakesTheLimitAlongTheSlip) {
  // The pair's own shear (300 Pa) lies below the limit (364 Pa): sliding takes the full limit
  // anyway, along the slip, whatever the sign of the shear; the slip's normal part and its
  // size do not count.
  const SymTensor P{{-500, -1000, -500, 300, 0, 0}};
  for (const double u : {0.1, -0.1, 5.0}) {
    const BedPairTraction<2> b = bedPairTraction<2>(P, up, tan20, Vec<2>(u, 0.05));
    EXPECT_NEAR((b.slide - Vec<2>(std::copysign(tan20 * 1000, u), 0)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((b.slipAlong - Vec<2>(u, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(b.limit, tan20 * 1000, 1e-9);
  }
}

TEST(BedFrictionCoulomb, StickKeepsTheShearBelowTheLimit) {
  const BedPairTraction<2> b =
      bedPairTraction<2>(SymTensor{{-500, -1000, -500, 300, 0, 0}}, up, tan20, Vec<2>::Zero());
  EXPECT_EQ(b.stick, Vec<2>(300, 0));
  EXPECT_EQ(b.tau, Vec<2>(300, 0));
  EXPECT_EQ(b.slide, Vec<2>::Zero()); // no slip, no direction
}

TEST(BedFrictionCoulomb, StickLimitsTheShear) {
  const BedPairTraction<2> b =
      bedPairTraction<2>(SymTensor{{-500, -1000, -500, -800, 0, 0}}, up, tan20, Vec<2>::Zero());
  EXPECT_NEAR(b.stick[0], -tan20 * 1000, 1e-9);
}

TEST(BedFrictionCoulomb, NoNormalCompressionNoFriction) {
  const BedPairTraction<2> b =
      bedPairTraction<2>(SymTensor{{0, 200, 0, 300, 0, 0}}, up, 0.5, Vec<2>(1, 0));
  EXPECT_EQ(b.limit, 0.0);
  EXPECT_EQ(b.stick, Vec<2>::Zero());
  EXPECT_EQ(b.slide, Vec<2>::Zero());
}

TEST(BedFrictionCoulomb, InclinedWallIn3D) {
  // An inclined plane and a slip with a normal part: the tangential traction is the traction's
  // part along the plane, the sliding one the limit along the slip's tangential part.
  const Vec<3> n = Vec<3>(1, 2, 2) / 3.0;
  const SymTensor P{{-1000, -800, -1200, 400, -300, 200}};
  const Vec<3> t = stressDot<3>(P, n);
  const Vec<3> slip(0.3, -0.2, 0.5);
  const BedPairTraction<3> b = bedPairTraction<3>(P, n, 0.5, slip);
  EXPECT_NEAR((b.tau - (t - t.dot(n) * n)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(b.limit, 0.5 * -t.dot(n), 1e-9);
  EXPECT_NEAR((b.slide - b.limit * (slip - slip.dot(n) * n).normalized()).norm(), 0.0, 1e-9);
  EXPECT_NEAR(b.slide.dot(n), 0.0, 1e-12);
}

TEST(BedFrictionCoulomb, BlendSlidesOnceFullFrictionWouldReverseTheSlipWithinAStep) {
  EXPECT_DOUBLE_EQ(bedFrictionBlend(0.0, 100.0, 1e-4), 0.0);
  EXPECT_DOUBLE_EQ(bedFrictionBlend(0.005, 100.0, 1e-4), 0.5); // full friction takes off 0.01
  EXPECT_DOUBLE_EQ(bedFrictionBlend(0.02, 100.0, 1e-4), 1.0);
  EXPECT_DOUBLE_EQ(bedFrictionBlend(0.02, 0.0, 1e-4), 1.0); // no friction to overshoot
}

// A soil block on a frictional bed; the slope is modelled by tilting gravity by theta, so the
// bed is the floor of a tank. The block starts off the side wall with the geostatic stress of
// the normal gravity and the downslope speed v0. From the second half of the run (T/2 to T):
// the mean downslope acceleration a of the block's centroid, the friction coefficient
// mu = (g sin theta - a) / (g cos theta), and the bed's mean normal force per unit width
// M (g cos theta + a_n), a_n the centroid's mean acceleration normal to the bed (the block's
// weight on the bed when it stays on it).
struct SlidingBlock {
  double theta = 35, delta = 20; // degrees
  double width = 0.2, height = 0.1, dp = 0.01;
  double rho = 2100, E = 1e6, cohesion = 5e3, phi = 30;
  double v0 = 0.0, T = 0.3;
  double bedLength = 1.0;
};

struct BlockMotion {
  double displacement = 0.0, friction = 0.0, acceleration = 0.0, normalForce = 0.0, mass = 0.0;
  double maxShearStress = 0.0; // max |sigma_xy| of the block at T
};

BlockMotion slide(const SlidingBlock& b, std::string* log) {
  const double theta = b.theta * pi / 180, g = 9.81;
  test::TankSpec spec;
  spec.soil = true;
  spec.width = b.bedLength;
  spec.height = 2 * b.height;
  spec.waterWidth = b.width;
  spec.waterHeight = b.height;
  spec.dp = b.dp;
  spec.soilRho = b.rho;
  spec.E = b.E;
  spec.cohesion = b.cohesion;
  spec.phi = b.phi;
  spec.g = g * std::cos(theta); // the initial geostatic stress under the normal gravity
  spec.endTime = b.T;
  spec.writeInterval = 0.5 * b.T;
  CaseSetup<2> setup = test::tankSetup(spec);
  // Move the block off the side wall and give it its speed; gravity tilted downslope (+x).
  ParticleSet<2>& p = setup.particles;
  for (std::size_t i = 0; i < p.owned; ++i)
    if (p.role[i] == Role::Soil) {
      p.position[i][0] += 0.3;
      p.velocity[i][0] = b.v0;
    }
  setup.g = Vec<2>(g * std::sin(theta), -g * std::cos(theta));
  setup.patches.at(0).frictionAngle = b.delta;
  resolveCase(setup);
  const auto soilMean = [](const ParticleSet<2>& q, const auto& field, int d) {
    double s = 0;
    int n = 0;
    for (std::size_t i = 0; i < q.owned; ++i)
      if (q.role[i] == Role::Soil) s += field[i][d], ++n;
    return s / n;
  };
  BlockMotion m;
  for (std::size_t i = 0; i < p.owned; ++i)
    if (p.role[i] == Role::Soil) m.mass += p.mass[i];
  const double x0 = soilMean(p, p.position, 0);
  std::ostringstream out;
  Simulation<2> sim(std::move(setup), out);
  // writeInterval T/2: the steps land on T/2 and on T.
  while (sim.time() < 0.5 * b.T)
    sim.advance();
  const ParticleSet<2> mid = sim.particles();
  while (sim.time() < b.T)
    sim.advance();
  if (log) *log = out.str();
  const ParticleSet<2>& end = sim.particles();
  m.acceleration = (soilMean(end, end.velocity, 0) - soilMean(mid, mid.velocity, 0)) / (0.5 * b.T);
  const double aNormal =
      (soilMean(end, end.velocity, 1) - soilMean(mid, mid.velocity, 1)) / (0.5 * b.T);
  m.displacement = soilMean(end, end.position, 0) - x0;
  m.friction = (g * std::sin(theta) - m.acceleration) / (g * std::cos(theta));
  m.normalForce = m.mass * (g * std::cos(theta) + aNormal);
  for (std::size_t i = 0; i < end.owned; ++i)
    if (end.role[i] == Role::Soil)
      m.maxShearStress = std::max(m.maxShearStress, std::abs(end.stress[i][SymTensor::XY]));
  return m;
}

// The block of the earlier tests: 0.2 m x 0.1 m, dp 0.01, E 1 MPa, on a 35-degree slope.
BlockMotion blockMotion(double thetaDeg, double deltaDeg, std::string* log, double cohesion = 5e3) {
  SlidingBlock b;
  b.theta = thetaDeg;
  b.delta = deltaDeg;
  b.cohesion = cohesion;
  return slide(b, log);
}

TEST(BedFrictionCoulomb, ABlockSlidingOnALevelBedMeetsOnlyTheBedsFriction) {
  // A block moving at 2 m/s on a level bed of 1 degree slides as a rigid body: it decelerates
  // at g tan(delta) = 0.171 m/s^2 and keeps the stress of the same block at rest (the elastic
  // block's free sides settle under its weight). The wall's own (zero) velocity in the soil's
  // velocity gradient would read a shear rate of about v0 / dp in the bed layer, an elastic
  // shear stress there that the wall's ghost stress passes on as drag: measured 0.53 m/s^2 and
  // 15.8 kPa that way (against 0.175 m/s^2 and 322 Pa, 338 Pa at rest).
  SlidingBlock b;
  b.theta = 0;
  b.delta = 1;
  b.T = 0.1;
  std::string log;
  const BlockMotion rest = slide(b, &log);
  b.v0 = 2.0;
  const BlockMotion moving = slide(b, &log);
  const double weight = b.rho * 9.81 * b.height; // the bed's normal stress, Pa
  EXPECT_NEAR(moving.acceleration, -9.81 * std::tan(pi / 180), 0.05) << log;
  EXPECT_LT(moving.maxShearStress, rest.maxShearStress + 0.02 * weight) << log;
}

// Heller's slide (cases/hellerSlide2D: 0.6 m x 0.118 m of gravel, 1720 kg/m^3, E 20 MPa,
// c 20 Pa, phi 34) released at V_box = 3.25 m/s on the 45-degree ramp with 24 degrees of bed
// friction: its centroid accelerates at g (sin a - tan d cos a) = 3.85 m/s^2, and the bed
// carries the block's weight normal to it, M g cos a.
SlidingBlock hellerBlock(double dp) {
  SlidingBlock b;
  b.theta = 45;
  b.delta = 24;
  b.width = 0.6;
  b.height = 0.118;
  b.dp = dp;
  b.rho = 1720;
  b.E = 2e7;
  b.cohesion = 20;
  b.phi = 34;
  b.v0 = 3.25;
  b.T = 0.2;
  b.bedLength = 2.0;
  return b;
}

const double hellerBlockAcceleration =
    9.81 * (std::sin(pi / 4) - std::tan(24 * pi / 180) * std::cos(pi / 4));

TEST(BedFrictionCoulomb, HellerSlideBlockAcceleratesAtTheCoulombRate) {
  // dp 0.02 (measured 3.866 m/s^2, normal force 0.986 M g cos a). Bounds 2 %.
  std::string log;
  const BlockMotion m = slide(hellerBlock(0.02), &log);
  EXPECT_NEAR(m.acceleration / hellerBlockAcceleration, 1.0, 0.02) << log;
  EXPECT_NEAR(m.normalForce / (m.mass * 9.81 * std::cos(pi / 4)), 1.0, 0.02);
}

TEST(BedFrictionCoulomb, DISABLED_HellerSlideBlockConvergesWithResolution) {
  // dp 0.01 and 0.005, each within 2 % of Coulomb's rate, of each other, and the normal force
  // within 2 % of M g cos a (measured 3.834 and 3.853 m/s^2, 1.000 and 0.995). Run by
  // cases/hellerSlide2DBlock/slideBlockConvergence.sh, run by its Allrun (minutes).
  std::string log;
  const BlockMotion coarse = slide(hellerBlock(0.01), &log);
  const BlockMotion fine = slide(hellerBlock(0.005), &log);
  for (const BlockMotion* m : {&coarse, &fine}) {
    std::printf("a = %.4f m/s^2 (Coulomb %.4f), normal force %.4f of M g cos a\n", m->acceleration,
                hellerBlockAcceleration, m->normalForce / (m->mass * 9.81 * std::cos(pi / 4)));
    EXPECT_NEAR(m->acceleration / hellerBlockAcceleration, 1.0, 0.02) << log;
    EXPECT_NEAR(m->normalForce / (m->mass * 9.81 * std::cos(pi / 4)), 1.0, 0.02);
  }
  EXPECT_NEAR(fine.acceleration / coarse.acceleration, 1.0, 0.02);
}

TEST(BedFrictionCoulomb, BlockSlidesAboveTheFrictionAngle) {
  // Rigid sliding: x = g (sin theta - tan delta cos theta) T^2 / 2 = 0.122 m at theta = 35.
  // Measured 0.074 m (61 %), and a friction coefficient of 0.58 while sliding (against
  // tan 20 = 0.36): the bed's pairs add resistance of their own at this dp (10 layers). Why:
  // the wall's normal force on the sliding elastic block rings with a growing amplitude (330 +- 30
  // N/m at the start, -450 to +1100 by t = 0.3 s; the same on a 1-degree bed), the bed layer
  // passing over the wall's particles at about the block's own vertical frequency, and the
  // friction, which takes only the compressive pairs, rectifies it: the friction limit summed over
  // the pairs is 0.53 of the mean normal force. A limit from each particle's mean pair traction
  // instead of each pair's (0.555) and friction without its complementary shear (0.537) change
  // little. Bounds: at least half the rigid displacement, at most all of it.
  std::string log;
  const double theta = 35 * pi / 180, T = 0.3;
  const double expected = 0.5 * 9.81 * (std::sin(theta) - tan20 * std::cos(theta)) * T * T;
  const BlockMotion m = blockMotion(35, 20, &log);
  EXPECT_GT(m.displacement, 0.5 * expected) << log;
  EXPECT_LT(m.displacement, 1.05 * expected) << log;
  EXPECT_GT(m.friction, tan20) << log;
}

TEST(BedFrictionCoulomb, GranularMassSlidesAtTheBedFrictionCoefficient) {
  // A cohesionless (phi 30) mass released on the 35-degree slope flows as it slides, and its
  // centre of mass decelerates by the bed's friction alone: mu = tan(delta) = 0.364. Measured
  // 0.382 (dp 0.01) and 0.377 (dp 0.005): the plastic mass damps the ringing that gives the
  // elastic block its excess. Bounds -5 % / +8 %.
  std::string log;
  const double mu = blockMotion(35, 20, &log, 0.0).friction;
  EXPECT_GT(mu, 0.95 * tan20) << log;
  EXPECT_LT(mu, 1.08 * tan20) << log;
}

TEST(BedFrictionCoulomb, ANearlySmoothBedLetsTheBlockSlide) {
  // delta = 1 degree: the bed's friction is the bed's, not the soil's own shear. Measured
  // 0.019 while sliding (tan 1 = 0.017). Bound 0.1.
  std::string log;
  EXPECT_LT(blockMotion(35, 1, &log).friction, 0.1) << log;
}

TEST(BedFrictionCoulomb, BlockStaysBelowTheFrictionAngle) {
  // Below delta the bed holds the block: only the elastic settling under the tilted gravity
  // (about 0.1 mm here) and no creep; bound 1 mm = dp / 10.
  std::string log;
  const double x = blockMotion(10, 20, &log).displacement;
  EXPECT_LT(std::abs(x), 1e-3) << log;
}

} // namespace
} // namespace sph
