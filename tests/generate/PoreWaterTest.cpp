// sphGenerate's pore water (lib/generate/PoreWater.hpp, share/docs/sphGenerate.md "Pore water"):
// a porous soil under water starts saturated, with a water particle on each of its lattice
// points below the still water's surface, at the hydrostatic pressure and the superficial
// density eps rho_w of the porous coupling; the grains at their buoyant effective stress.
#include "generate/PoreWater.hpp"

#include "GenerateFixture.hpp"
#include "materials/TaitEOS.hpp"
#include "support/InputErrorOf.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

using namespace sph;
using sph::test::GenerateCase;
using sph::test::geoRectangle;

namespace {

const char* porousMaterials = R"(
water  { type water; rho0 1000; c0 20; }
gravel { type druckerPrager; rho 1600; E 1e6; nu 0.3; phi 35; K0 0.5; }
sand   { type druckerPrager; rho 2000; E 1e6; nu 0.3; phi 30; }
interactions { water-gravel { type porous; porosity 0.4; grainDiameter 0.001; } }
)";

// A gravel layer 0.2 m x 0.1 m under 0.2 m of water, dp 0.02 (10 x 5 soil, 10 x 10 water).
const std::string layer =
    geoRectangle("bed", 0, 0, 0.2, 0.1) + geoRectangle("water", 0, 0.1, 0.2, 0.3, 5);

std::string dict(const std::string& bed, const std::string& extra = "waterLevel 0.3;") {
  return "geometry \"geometry/case.geo\"; dp 0.02; dimension 2;\n" + extra +
         "\nregions { water { material water; } bed { " + bed + " } }\n";
}

Generation<2> generate(const GenerateCase& c, const std::string& d) {
  return c.generate<2>(layer, d, GenerateCase::gravity<2>(), nullptr, porousMaterials);
}

/// The InputError of `f` (printed), with every one of `words` in it.
void expectInputError(const std::function<void()>& f, std::initializer_list<std::string> words) {
  const std::string message = test::inputErrorOf(f);
  std::printf("%s\n", message.c_str());
  for (const std::string& w : words)
    EXPECT_THAT(message, testing::HasSubstr(w));
}

} // namespace

TEST(PoreWater, ASaturatedLayerGetsWaterOnEveryLatticePointOfItsPores) {
  const GenerateCase c("pores");
  const Generation<2> r = generate(c, dict("material gravel; saturated yes;"));
  const ParticleSet<2>& p = r.particles;
  const double g = 9.81, n = 0.4, dp = 0.02, h = 1.2 * dp;
  const TaitEOS eos(1000, 20, 7);
  std::size_t soil = 0, pores = 0, open = 0, interior = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double y = p.position[i].y();
    if (p.role[i] == Role::Soil) {
      ++soil;
      // Effective geostatic under the buoyant weight: the pore water carries its own weight.
      EXPECT_NEAR(p.stress[i][SymTensor::YY], -(1600 - (1 - n) * 1000) * g * (0.1 - y), 1e-9);
      EXPECT_NEAR(p.stress[i][SymTensor::XX], 0.5 * p.stress[i][SymTensor::YY], 1e-9);
      continue;
    }
    ASSERT_EQ(p.role[i], Role::Water);
    ASSERT_EQ(p.material[i], 0);
    EXPECT_NEAR(p.pressure[i], 1000 * g * (0.3 - y), 1e-9); // hydrostatic from waterLevel
    EXPECT_DOUBLE_EQ(p.mass[i], p.density[i] * dp * dp);    // the lattice cell's water
    const double superficial = p.density[i] / eos.density(p.pressure[i]); // eps
    if (y < 0.1) {
      ++pores;
      bool onAGrain = false;
      for (std::size_t s = 0; s < p.size(); ++s)
        onAGrain = onAGrain || (p.role[s] == Role::Soil && p.position[s] == p.position[i]);
      EXPECT_TRUE(onAGrain) << "pore water off the soil's lattice at y " << y;
      EXPECT_LT(superficial, 1.0);
      // Two kernel supports from the layer's sides (none of its kernel cut): eps = n to the
      // lattice's kernel sum (1 within 1 %).
      const double x = p.position[i].x();
      if (x > 2 * h && x < 0.2 - 2 * h && y > 2 * h && y < 0.1 - 2 * h) {
        ++interior;
        EXPECT_NEAR(superficial, n, 0.01) << "at " << x << " " << y;
      }
    } else {
      ++open;
      if (y > 0.1 + 2 * h) {
        EXPECT_DOUBLE_EQ(superficial, 1.0); // no soil in its kernel
      }
    }
  }
  EXPECT_EQ(soil, 50u);
  EXPECT_EQ(pores, 50u);
  EXPECT_EQ(open, 100u);
  EXPECT_GT(interior, 0u);
  ASSERT_EQ(r.summary.size(), 3u);
  EXPECT_EQ(r.summary[2].group, "bed pores");
  EXPECT_EQ(r.summary[2].count, 50u);
}

TEST(PoreWater, AWaterTableInsideTheSoilFillsOnlyThePoresBelowIt) {
  // No open water, the still water's surface 0.05 m up the layer: pores below it, the grains
  // above dry (rho g) and buoyant below (Terzaghi).
  const GenerateCase c("table");
  const Generation<2> r = c.generate<2>(geoRectangle("bed", 0, 0, 0.2, 0.1),
                                        "geometry \"geometry/case.geo\"; dp 0.02; waterLevel "
                                        "0.05; regions { bed { material gravel; saturated yes; } }",
                                        GenerateCase::gravity<2>(), nullptr, porousMaterials);
  const ParticleSet<2>& p = r.particles;
  std::size_t pores = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double y = p.position[i].y();
    if (p.role[i] == Role::Water) {
      ++pores;
      EXPECT_LT(y, 0.05);
      continue;
    }
    const double law = -9.81 * (1600 * (0.1 - std::max(y, 0.05)) + 1000 * std::max(0.05 - y, 0.0));
    EXPECT_NEAR(p.stress[i][SymTensor::YY], law, 1e-9) << "at y " << y;
  }
  EXPECT_EQ(pores, 20u); // rows y = 0.01 and 0.03
}

TEST(PoreWater, ASaturatedBoxIn3D) {
  // 0.2 x 0.2 x 0.1 m of gravel, the still water's surface 0.1 m above it (no open water
  // generated): 10 x 10 x 5 pores, hydrostatic, n rho_w inside, the grains buoyant.
  const GenerateCase c("pores3d");
  const std::string geo = "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 0.2, 0.2, 0.1};\n"
                          "Physical Volume(\"bed\") = {1};\n";
  const Generation<3> r =
      c.generate<3>(geo,
                    "geometry \"geometry/case.geo\"; dp 0.02; dimension 3; waterLevel 0.2; "
                    "regions { bed { material gravel; saturated yes; } }",
                    GenerateCase::gravity<3>(), nullptr, porousMaterials);
  const ParticleSet<3>& p = r.particles;
  const TaitEOS eos(1000, 20, 7);
  std::size_t pores = 0, interior = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<3>& x = p.position[i];
    if (p.role[i] == Role::Soil) {
      EXPECT_NEAR(p.stress[i][SymTensor::ZZ], -(1600 - 0.6 * 1000) * 9.81 * (0.1 - x.z()), 1e-9);
      continue;
    }
    ++pores;
    EXPECT_NEAR(p.pressure[i], 1000 * 9.81 * (0.2 - x.z()), 1e-9);
    EXPECT_DOUBLE_EQ(p.mass[i], p.density[i] * 8e-6);
    const double h2 = 2 * 1.2 * 0.02; // a kernel support from every side
    if ((x.array() > h2).all() && x.x() < 0.2 - h2 && x.y() < 0.2 - h2 && x.z() < 0.1 - h2) {
      ++interior;
      EXPECT_NEAR(p.density[i] / eos.density(p.pressure[i]), 0.4, 0.015);
    }
  }
  EXPECT_EQ(pores, 500u);
  EXPECT_GT(interior, 0u);
}

TEST(PoreWater, BadSaturationNamesTheKeyAndWhy) {
  const GenerateCase c("poreErrors");
  expectInputError([&] { generate(c, dict("material gravel; saturated yes;", "")); },
                   {"generateDict", "saturated", "waterLevel"});
  expectInputError([&] { generate(c, dict("material sand; saturated yes;")); },
                   {"regions/bed", "saturated", "virtualProperties", "type porous"});
  expectInputError(
      [&] {
        c.generate<2>(layer,
                      "geometry \"geometry/case.geo\"; dp 0.02; waterLevel 0.3; regions { water "
                      "{ material water; saturated yes; } bed { material gravel; saturated yes; "
                      "} }",
                      GenerateCase::gravity<2>(), nullptr, porousMaterials);
      },
      {"regions/water", "saturated", "soil region"});
  // Porous soil under water that does not say its pores' state.
  expectInputError([&] { generate(c, dict("material gravel;", "")); },
                   {"regions/bed", "porous", "saturated yes", "saturated no"});
  // The water's surface above the still water's level, the level below the layer.
  expectInputError([&] { generate(c, dict("material gravel; saturated yes;", "waterLevel 0.2;")); },
                   {"waterLevel", "above", "region water"});
  expectInputError(
      [&] {
        c.generate<2>(geoRectangle("bed", 0, 0, 0.2, 0.1),
                      "geometry \"geometry/case.geo\"; dp 0.02; waterLevel -0.01; regions { bed "
                      "{ material gravel; saturated yes; } }",
                      GenerateCase::gravity<2>(), nullptr, porousMaterials);
      },
      {"saturated", "waterLevel -0.01", "no pore to fill"});
  // Dry pores under water when the user says so: no pore water, no error.
  const Generation<2> dry = generate(c, dict("material gravel; saturated no;", ""));
  EXPECT_EQ(dry.summary.size(), 2u);
}
