#include "generate/InitialState.hpp"

#include "GenerateFixture.hpp"

#include <gtest/gtest.h>

using namespace sph;
using sph::test::GenerateCase;
using sph::test::geoRectangle;

namespace {

constexpr double g = 9.81;
const TaitEOS eos{1000.0, 30.0, 7.0};

std::string dict(const std::string& regions) {
  return "geometry \"geometry/case.geo\"; dp 0.02; dimension 2; regions {" + regions + "}";
}

} // namespace

TEST(InitialState, HydrostaticWaterAtEveryParticle) {
  const GenerateCase c("hydrostatic");
  const auto r =
      c.generate<2>(geoRectangle("water", 0, 0, 0.4, 0.3), dict("water { material water; }"));
  const ParticleSet<2>& p = r.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double expected = 1000.0 * g * (0.3 - p.position[i].y());
    ASSERT_NEAR(p.pressure[i], expected, 1e-9 * 1000 * g);
    ASSERT_NEAR(p.density[i], eos.density(expected), 1e-10);
    ASSERT_EQ(p.stress[i][SymTensor::YY], 0.0); // the water's stress is -p I: not stored
  }
}

TEST(InitialState, GeostaticSoilWithK0) {
  const GenerateCase c("geostatic");
  const auto r =
      c.generate<2>(geoRectangle("sand", 0, 0, 0.4, 0.2), dict("sand { material sand; }"));
  const ParticleSet<2>& p = r.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double sv = -2000.0 * g * (0.2 - p.position[i].y());
    ASSERT_NEAR(p.stress[i][SymTensor::YY], sv, 1e-9);
    ASSERT_NEAR(p.stress[i][SymTensor::XX], 0.5 * sv, 1e-9); // K0 0.5 in the fixture
    ASSERT_NEAR(p.stress[i][SymTensor::ZZ], 0.5 * sv, 1e-9);
    ASSERT_DOUBLE_EQ(p.stress[i][SymTensor::XY], 0.0);
    ASSERT_NEAR(p.pressure[i], -(2.0 * 0.5 * sv + sv) / 3.0, 1e-9);
    ASSERT_DOUBLE_EQ(p.density[i], 2000.0);
  }
}

TEST(InitialState, SubmergedSoilCarriesTheWaterAbove) {
  const GenerateCase c("submerged");
  const std::string geo =
      geoRectangle("sand", 0, 0, 0.4, 0.2, 1) + geoRectangle("water", 0, 0.2, 0.4, 0.5, 11);
  const auto r = c.generate<2>(geo, dict("sand { material sand; } water { material water; }"));
  const ParticleSet<2>& p = r.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double y = p.position[i].y();
    if (p.role[i] == Role::Water) {
      ASSERT_NEAR(p.pressure[i], 1000.0 * g * (0.5 - y), 1e-8);
    } else {
      // Its own weight with K0 = 0.5, the 0.3 m of water above in every direction.
      const double own = -2000.0 * g * (0.2 - y), pw = 1000.0 * g * 0.3;
      ASSERT_NEAR(p.stress[i][SymTensor::YY], own - pw, 1e-8);
      ASSERT_NEAR(p.stress[i][SymTensor::XX], 0.5 * own - pw, 1e-8);
      ASSERT_NEAR(p.stress[i][SymTensor::ZZ], 0.5 * own - pw, 1e-8);
    }
  }
}

TEST(InitialState, ColumnsAreFoundPerColumn) {
  // A step: the water is 0.3 deep on the left, 0.1 deep on the right.
  const GenerateCase c("step");
  const std::string geo =
      geoRectangle("deep", 0, 0, 0.2, 0.3, 1) + geoRectangle("shallow", 0.2, 0, 0.4, 0.1, 11);
  const auto r = c.generate<2>(geo, dict("deep { material water; } shallow { material water; }"));
  const ParticleSet<2>& p = r.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double top = p.position[i].x() < 0.2 ? 0.3 : 0.1;
    ASSERT_NEAR(p.pressure[i], 1000.0 * g * (top - p.position[i].y()), 1e-8);
  }
}

TEST(InitialState, GravityAlongZIn3D) {
  ParticleSet<3> p;
  p.materialNames = {"water"};
  p.resize(3);
  for (int i = 0; i < 3; ++i)
    p.position[i] = Vec<3>(0.05, 0.05, 0.05 + 0.1 * i);
  const MaterialTable m =
      MaterialTable::fromDictionary(Dictionary::fromString(sph::test::generateMaterials, "m"));
  setInitialState<3>(p, m, Vec<3>(0, 0, -g), 0.1);
  EXPECT_NEAR(p.pressure[0], 1000.0 * g * 0.25, 1e-9);
  EXPECT_NEAR(p.pressure[2], 1000.0 * g * 0.05, 1e-9);
  EXPECT_EQ(p.stress[0][SymTensor::ZZ], 0.0);
}

TEST(InitialState, WaterLevelGivesAllTheWaterOneHydrostaticPressure) {
  // A closed box under gravity tilted by 45 degrees: per column the water's tops would differ;
  // from the still water's level every particle has p = rho_w |g| (level - x.up).
  ParticleSet<2> p;
  p.materialNames = {"water"};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      const std::size_t k = p.size();
      p.resize(k + 1);
      p.position[k] = Vec<2>(0.01 + 0.02 * i, 0.01 + 0.02 * j);
      p.mass[k] = 1000 * 0.02 * 0.02;
    }
  const MaterialTable m =
      MaterialTable::fromDictionary(Dictionary::fromString(sph::test::generateMaterials, "m"));
  const Vec<2> tilted = g * Vec<2>(std::sqrt(0.5), -std::sqrt(0.5)), up = -tilted / g;
  setInitialState<2>(p, m, tilted, 0.02, Vec<2>::Zero(), 0.1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double pw = 1000.0 * g * (0.1 - p.position[i].dot(up));
    ASSERT_NEAR(p.pressure[i], pw, 1e-9);
    ASSERT_NEAR(p.mass[i], eos.density(pw) * 0.02 * 0.02, 1e-12); // the cell's compressed water
  }
}

TEST(InitialState, PorousSoilUnderWaterStartsAtItsEffectiveStress) {
  // The submerged layer in a porous coupling, its pores left empty (saturated no): its stress
  // is effective stress, its own weight alone; the water above is the pore water's load.
  const GenerateCase c("porousSubmerged");
  const std::string geo =
      geoRectangle("sand", 0, 0, 0.4, 0.2, 1) + geoRectangle("water", 0, 0.2, 0.4, 0.5, 11);
  const std::string materials = std::string(sph::test::generateMaterials) +
                                "interactions { water-sand { type porous; porosity 0.4; "
                                "grainDiameter 0.001; } }\n";
  const auto r =
      c.generate<2>(geo, dict("sand { material sand; saturated no; } water { material water; }"),
                    GenerateCase::gravity<2>(), nullptr, materials);
  const ParticleSet<2>& p = r.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.role[i] != Role::Soil) continue;
    const double own = -2000.0 * g * (0.2 - p.position[i].y());
    ASSERT_NEAR(p.stress[i][SymTensor::YY], own, 1e-8);
    ASSERT_NEAR(p.stress[i][SymTensor::XX], 0.5 * own, 1e-8);
  }
}
