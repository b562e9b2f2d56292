#include "walls/PrescribedMotion.hpp"

#include "core/Error.hpp"
#include "io/Dictionary.hpp"
#include "support/TankCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace sph {
namespace {

constexpr double pi = std::numbers::pi;

PrescribedMotion<2> motionFromTable(const std::string& table, const std::string& keys) {
  const auto dir = test::freshFolder("motion");
  test::writeText(dir / "constant/motion.dat", table);
  const Dictionary d = Dictionary::fromString("type table; file \"constant/motion.dat\"; " + keys);
  PrescribedMotion<2> m = PrescribedMotion<2>::fromDictionary(d, dir);
  std::filesystem::remove_all(dir);
  return m;
}

TEST(PrescribedMotion, DisplacementTableIsLinearAndHoldsAtItsEnd) {
  const auto m = motionFromTable("# t dx dy\n0 0 0\n1 0.1 0\n2 0.1 0.2\n", "");
  EXPECT_NEAR((m.translation(0.5) - Vec<2>(0.05, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((m.velocity(0.5) - Vec<2>(0.1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((m.velocity(1.5) - Vec<2>(0, 0.2)).norm(), 0, 1e-15);
  EXPECT_NEAR((m.translation(3.0) - Vec<2>(0.1, 0.2)).norm(), 0, 1e-15);
  EXPECT_EQ(m.velocity(3.0), Vec<2>::Zero());
  EXPECT_EQ(m.velocity(-1.0), Vec<2>::Zero());
  // A linear displacement has no acceleration, also on its knots: a step that starts on one
  // (t = 0, or a knot on a write time) once got dv / 2e-6 = 5e4 m/s^2 here.
  for (double t : {0.0, 0.5, 1.0, 2.0})
    EXPECT_EQ(m.pointAcceleration(Vec<2>(0.3, 0.4), t), Vec<2>::Zero()) << "t = " << t;
}

// Where the wall rests (sphGenerate lays a braked box's corner by it): a displacement table from
// its last row on, a velocity table only if it ends at rest.
TEST(PrescribedMotion, RestsAtTheTableEndUnlessItsVelocityGoesOn) {
  EXPECT_EQ(motionFromTable("0 0 0\n1 0.1 0\n2 0.1 0.2\n", "").restTime(), 2.0);
  const auto braked = motionFromTable("0 0 0\n0.1 2 -2\n0.2 0 0\n", "quantity velocity;");
  EXPECT_EQ(braked.restTime(), 0.2);
  EXPECT_NEAR((braked.move(Vec<2>(1, 1), 0.0, 0.2) - Vec<2>(1.2, 0.8)).norm(), 0, 1e-15);
  EXPECT_FALSE(motionFromTable("0 0 0\n1 1 0\n", "quantity velocity;").restTime());
  EXPECT_FALSE(motionFromTable("0 0 0 0\n1 0 0 5\n", "quantity velocity;").restTime());
}

TEST(PrescribedMotion, VelocityTableIsIntegratedExactly) {
  // v_x ramps from 0 to 2 m/s over 1 s (a = 2 m/s^2), then holds.
  const auto m = motionFromTable("0 0 0\n1 2 0\n", "quantity velocity;");
  EXPECT_NEAR(m.translation(0.5)[0], 0.25, 1e-15); // a t^2 / 2
  EXPECT_NEAR(m.translation(1.0)[0], 1.0, 1e-15);
  EXPECT_NEAR(m.translation(2.0)[0], 3.0, 1e-15); // then 2 m/s
  EXPECT_NEAR(m.velocity(0.25)[0], 0.5, 1e-15);
  EXPECT_NEAR(m.velocity(5.0)[0], 2.0, 1e-15);
  EXPECT_EQ(m.velocity(-0.1), Vec<2>::Zero()); // at rest before the table
  EXPECT_NEAR((m.pointAcceleration(Vec<2>(1, 1), 0.0) - Vec<2>(2, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((m.pointAcceleration(Vec<2>(1, 1), 0.7) - Vec<2>(2, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(m.pointAcceleration(Vec<2>(1, 1), 1.5), Vec<2>::Zero());
  // The wall's velocity is the derivative of its position, on a segment and past the end.
  const Vec<2> x0(0.2, 0.1);
  for (double t : {0.3, 1.4}) {
    const double h = 1e-5;
    const Vec<2> fd = (m.move(x0, 0, t + h) - m.move(x0, 0, t - h)) / (2 * h);
    EXPECT_NEAR((fd - m.pointVelocity(m.move(x0, 0, t), t)).norm(), 0, 1e-8) << "t = " << t;
  }
}

TEST(PrescribedMotion, RotationTurnsAboutTheOriginWithItsCentripetalAcceleration) {
  // 90 degrees about (1, 0) in 1 s, at constant angular velocity pi/2 rad/s.
  const auto m = motionFromTable("0 0 0 0\n1 0 0 90\n", "origin (1 0);");
  EXPECT_NEAR((m.move(Vec<2>(2, 0), 0, 1) - Vec<2>(1, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR((m.move(Vec<2>(1, 1), 1, 0) - Vec<2>(2, 0)).norm(), 0, 1e-12);
  const double w = pi / 2;
  const Vec<2> x = m.move(Vec<2>(2, 0), 0, 0.5); // 45 degrees round, radius 1
  const Vec<2> r = x - Vec<2>(1, 0);
  EXPECT_NEAR((m.pointVelocity(x, 0.5) - w * Vec<2>(-r[1], r[0])).norm(), 0, 1e-12);
  EXPECT_NEAR((m.pointAcceleration(x, 0.5) + w * w * r).norm(), 0, 1e-12);
}

TEST(PrescribedMotion, RotatingVelocityTableAddsTheTangentialAcceleration) {
  // omega ramps from 0 to 90 deg/s over 1 s about (0, 0): alpha = pi/2 rad/s^2.
  const auto m = motionFromTable("0 0 0 0\n1 0 0 90\n", "quantity velocity;");
  const double t = 0.5, alpha = pi / 2, w = alpha * t;
  const Vec<2> x = m.move(Vec<2>(1, 0), 0, t);
  const Vec<2> expected = alpha * Vec<2>(-x[1], x[0]) - w * w * x;
  EXPECT_NEAR((m.pointAcceleration(x, t) - expected).norm(), 0, 1e-12);
  EXPECT_NEAR(m.angle(1.0), pi / 4, 1e-15); // the integral of omega: 45 degrees
}

TEST(PrescribedMotion, TurnsAboutItsAxisIn3D) {
  // 90 degrees about the x axis through (0 0 1) in 1 s, while moving 1 m along x.
  const auto dir = test::freshFolder("motion3D");
  test::writeText(dir / "constant/motion.dat", "0 0 0 0 0\n1 1 0 0 90\n");
  const Dictionary d = Dictionary::fromString(
      "type table; file \"constant/motion.dat\"; origin (0 0 1); axis (2 0 0);");
  const PrescribedMotion<3> m = PrescribedMotion<3>::fromDictionary(d, dir);
  std::filesystem::remove_all(dir);
  EXPECT_NEAR((m.move(Vec<3>(0, 1, 1), 0, 1) - Vec<3>(1, 0, 2)).norm(), 0, 1e-12);
  const double w = pi / 2;
  const Vec<3> x = m.move(Vec<3>(0.3, 1, 1), 0, 0.5);
  const Vec<3> r = x - Vec<3>(0.5, 0, 1); // from the moved origin
  EXPECT_NEAR(r[0], 0.3, 1e-12);          // along the axis: no turning there
  const Vec<3> across(0, r[1], r[2]);
  EXPECT_NEAR((m.pointVelocity(x, 0.5) - Vec<3>(1, 0, 0) - w * Vec<3>(1, 0, 0).cross(r)).norm(), 0,
              1e-12);
  EXPECT_NEAR((m.pointAcceleration(x, 0.5) + w * w * across).norm(), 0, 1e-12);
}

TEST(PrescribedMotion, BadTablesAreErrorsNamingTheLine) {
  const auto message = [](const std::string& table) {
    try {
      motionFromTable(table, "");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("0 0 0\n0 1 0\n").find("motion.dat:2: times must increase"), std::string::npos);
  EXPECT_NE(message("0 0\n").find("motion.dat:1: expected 3 or 4 columns"), std::string::npos);
  EXPECT_NE(message("0 0 x\n").find("motion.dat:1: not a number"), std::string::npos);
  EXPECT_NE(message("# nothing\n").find("the motion table is empty"), std::string::npos);
  const auto dir = test::freshFolder("noMotion");
  const Dictionary d = Dictionary::fromString("type table; file \"constant/none.dat\";");
  EXPECT_THROW(PrescribedMotion<2>::fromDictionary(d, dir), InputError);
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace sph
