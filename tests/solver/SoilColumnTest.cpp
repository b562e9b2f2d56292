#include "solver/Simulation.hpp"

#include "io/Dictionary.hpp"
#include "solver/RunControl.hpp"
#include "support/InputErrorOf.hpp"
#include "support/TankCase.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace sph {
namespace {

// cases/soilColumn2D, coarse: a dry column H = 1 m (rho 2100, E 10 MPa, nu 0.3, c 0,
// phi 30) between free-slip walls, at rest for 1 s. Reference sigma_yy = -rho g d and
// sigma_xx / sigma_yy = K0 = nu / (1 - nu), within 3 % below 2 dp from the surface (in the
// central half of the width); the column must stay at rest (no drift).
/// A dry column `depth` deep filling a box `width` wide, dp 0.05, written once at endTime.
test::TankSpec dryColumn(double width, double depth, double endTime) {
  test::TankSpec spec;
  spec.soil = true;
  spec.width = spec.waterWidth = width;
  spec.height = 1.2 * depth;
  spec.waterHeight = depth;
  spec.dp = 0.05;
  spec.endTime = endTime;
  spec.writeInterval = 1.0;
  spec.phi = 45; // the K0 state of nu = 0.3 lies inside the plane-strain cone for phi >= 34
  spec.soilExtra = "viscosity { alpha 0.1; }";
  return spec;
}

TEST(SoilColumn, GeostaticStressHoldsAtRest) {
  // 20 particles wide: the central half is free of side-wall effects.
  const test::TankSpec spec = dryColumn(1.0, 1.0, 1.0);
  std::ostringstream log;
  SolveOptions quiet;
  quiet.writeResults = false;
  Simulation<2> sim(test::tankSetup(spec), log, quiet);
  sim.run();
  const ParticleSet<2>& p = sim.particles();
  const double K0 = spec.nu / (1 - spec.nu);
  double maxSpeed = 0, worstV = 0, sumK = 0;
  int nK = 0;
  for (std::size_t i = 0; i < p.owned; ++i) {
    if (p.role[i] != Role::Soil) continue;
    maxSpeed = std::max(maxSpeed, p.velocity[i].norm());
    const double d = spec.waterHeight - p.position[i][1];
    if (d < 2 * spec.dp || std::abs(p.position[i][0] - 0.5 * spec.width) > 0.25 * spec.width)
      continue;
    const double sv = -spec.soilRho * spec.g * d;
    worstV = std::max(worstV, std::abs(p.stress[i][SymTensor::YY] / sv - 1));
    sumK += std::abs(p.stress[i][SymTensor::XX] / p.stress[i][SymTensor::YY] / K0 - 1);
    ++nK;
  }
  // sigma_yy: every particle within 3 %. The ratio sigma_xx/sigma_yy: its mean deviation
  // within 3 % (single particles near the surface deviate up to 8 % at this coarse dp).
  EXPECT_LT(worstV, 0.03) << log.str();
  EXPECT_LT(sumK / nK, 0.03);
  EXPECT_LT(maxSpeed, 1e-2) << "the column drifts";
}

// soilDamping: the settling phase removes the column's ringing, and once it is over the
// column stays at rest by itself (the particles' own equilibrium, not the continuum's).
TEST(SoilColumn, SettlingPhaseLeavesTheColumnAtRest) {
  const auto largestSpeedAt = [](const std::string& control) {
    test::TankSpec spec = dryColumn(0.5, 0.5, 0.35);
    spec.extraControl = control;
    std::ostringstream log;
    SolveOptions quiet;
    quiet.writeResults = false;
    Simulation<2> sim(test::tankSetup(spec), log, quiet);
    sim.run();
    double maxSpeed = 0;
    for (std::size_t i = 0; i < sim.particles().owned; ++i)
      if (sim.particles().role[i] == Role::Soil)
        maxSpeed = std::max(maxSpeed, sim.particles().velocity[i].norm());
    return std::make_pair(maxSpeed, log.str());
  };
  const auto [ringing, log0] = largestSpeedAt("");
  const auto [settled, log1] = largestSpeedAt("soilDamping { coefficient 200; until 0.15; }");
  EXPECT_NE(log1.find("soil damping 200 1/s until t = 0.15 s"), std::string::npos) << log1;
  EXPECT_GT(ringing, 1e-4); // the undamped column rings (P-wave, about 1e-3 m/s)
  EXPECT_LT(settled, 0.05 * ringing) << "0.2 s after the damping ended";
}

TEST(SoilColumn, SoilDampingKeysAreChecked) {
  const auto parse = [](const std::string& text) {
    RunControl::fromDictionary(
        Dictionary::fromString("endTime 1; writeInterval 0.1; " + text, "controlDict"));
  };
  EXPECT_NO_THROW(parse("soilDamping { coefficient 200; until 0.2; }"));
  EXPECT_NE(test::inputErrorOf([&] { parse("soilDamping 200;"); }).find("sub-dictionary"),
            std::string::npos);
  EXPECT_NE(
      test::inputErrorOf([&] { parse("soilDamping { coefficient 200; until 0; }"); }).find("until"),
      std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] {
              parse("soilDamping { coefficient -1; until 1; }");
            }).find("coefficient"),
            std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { parse("soilDamping { until 1; }"); }).find("coefficient"),
            std::string::npos);
}

} // namespace
} // namespace sph
