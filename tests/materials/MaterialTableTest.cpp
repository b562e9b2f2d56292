// constant/materials: the coneMatch and densityRange keys of druckerPrager soil
// (share/docs/materials.md).
#include "materials/MaterialTable.hpp"

#include "core/Error.hpp"
#include "io/Dictionary.hpp"
#include "support/InputErrorOf.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <variant>

namespace sph {
namespace {

MaterialTable table(const std::string& extra) {
  const Dictionary d = Dictionary::fromString(
      "sand { type druckerPrager; rho 2000; E 1e7; nu 0.3; phi 30; " + extra + " }",
      "constant/materials");
  MaterialTable t = MaterialTable::fromDictionary(d);
  d.checkUnknownKeys();
  return t;
}

/// The sand of table(extra), a Drucker-Prager soil.
DruckerPragerBui2008 drucker(const std::string& extra) {
  return std::get<DruckerPragerBui2008>(table(extra).all().front().soil());
}

TEST(MaterialTable, ConeMatchDefaultsToPlaneStrain) {
  EXPECT_EQ(drucker("").coneMatch, ConeMatch::PlaneStrain);
}

TEST(MaterialTable, ConeMatchReadsEachChoice) {
  EXPECT_EQ(drucker("coneMatch planeStrain;").coneMatch, ConeMatch::PlaneStrain);
  EXPECT_EQ(drucker("coneMatch inner;").coneMatch, ConeMatch::Inner);
  const DruckerPragerBui2008 outer = drucker("coneMatch outer;");
  EXPECT_EQ(outer.coneMatch, ConeMatch::Outer);
  // The outer (compression) cone at phi 30: alpha = 2 sin / (sqrt(3) (3 - sin)) = 0.2309.
  EXPECT_NEAR(outer.alphaPhi(), 1.0 / (std::sqrt(3.0) * 2.5), 1e-12);
}

TEST(MaterialTable, BadConeMatchNamesFileKeyAndNearestChoice) {
  const std::string m = test::inputErrorOf([] { table("coneMatch outr;"); });
  EXPECT_NE(m.find("constant/materials"), std::string::npos) << m;
  EXPECT_NE(m.find("coneMatch"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'outer'"), std::string::npos) << m;
}

TEST(MaterialTable, DensityRangeDefaultsAndReads) {
  const DruckerPragerBui2008 d = drucker("");
  EXPECT_DOUBLE_EQ(d.densityMin, 0.98);
  EXPECT_DOUBLE_EQ(d.densityMax, 1.02);
  const DruckerPragerBui2008 w = drucker("densityRange (0.9 1.1);");
  EXPECT_DOUBLE_EQ(w.densityMin, 0.9);
  EXPECT_DOUBLE_EQ(w.densityMax, 1.1);
}

TEST(MaterialTable, BadDensityRangeNamesTheKey) {
  for (const char* bad : {"densityRange (1.1 1.2);", "densityRange (0 1.1);",
                          "densityRange (0.9 0.95);", "densityRange (0.9);"}) {
    const std::string m = test::inputErrorOf([&] { table(bad); });
    EXPECT_NE(m.find("densityRange"), std::string::npos) << bad << ": " << m;
    EXPECT_NE(m.find("constant/materials"), std::string::npos) << bad << ": " << m;
  }
}

// The interactions block: soil-water pairs by name, the reference paper's coupling.
MaterialTable withInteractions(const std::string& interactions) {
  const Dictionary d =
      Dictionary::fromString("sand { type druckerPrager; rho 2000; E 1e7; nu 0.3; phi 30; } "
                             "water { type water; c0 20; } interactions { " +
                                 interactions + " }",
                             "constant/materials");
  MaterialTable t = MaterialTable::fromDictionary(d);
  d.checkUnknownKeys();
  return t;
}

TEST(MaterialTable, InteractionsNameASoilAndAWaterAndTheirCoupling) {
  EXPECT_EQ(withInteractions("water-sand { type virtualProperties; }").size(), 2u);
  EXPECT_EQ(withInteractions("").size(), 2u);
  const std::pair<const char*, const char*> bad[] = {
      {"water-sand { type virtualProperty; }", "did you mean 'virtualProperties'"},
      {"water-snad { type virtualProperties; }", "did you mean 'sand'"},
      {"watersand { type virtualProperties; }", "joined by '-'"},
      {"water-water { type virtualProperties; }", "joins a water and a soil"},
      {"water-sand { type virtualProperties; drag 1; }", "drag"},
      {"water-sand virtualProperties;", "expected { type virtualProperties | porous; }"},
  };
  for (const auto& [text, expected] : bad) {
    const std::string m = test::inputErrorOf([&] { withInteractions(text); });
    EXPECT_NE(m.find(expected), std::string::npos) << text << ": " << m;
    EXPECT_NE(m.find("constant/materials"), std::string::npos) << text << ": " << m;
  }
}

TEST(MaterialTable, InteractionsChooseHowTheSoilCarriesTheWatersPressure) {
  // Effective stress unless an interaction names total stress; either name order.
  EXPECT_EQ(withInteractions("").interactionOf(0).stress, PoreStress::Effective);
  EXPECT_EQ(withInteractions("water-sand { type virtualProperties; }").interactionOf(0).stress,
            PoreStress::Effective);
  EXPECT_EQ(withInteractions("water-sand { type virtualProperties; stress total; }")
                .interactionOf(0)
                .stress,
            PoreStress::Total);
  const MaterialTable t = withInteractions("sand-water { type virtualProperties; stress total; }");
  ASSERT_EQ(t.interactions().size(), 1u);
  EXPECT_EQ(t.interactions()[0].soil, 0);
  EXPECT_EQ(t.interactions()[0].water, 1);
  EXPECT_EQ(t.interactionOf(0).stress, PoreStress::Total);
  const std::string m = test::inputErrorOf(
      [&] { withInteractions("water-sand { type virtualProperties; stress totl; }"); });
  EXPECT_NE(m.find("did you mean 'total'"), std::string::npos) << m;
}

TEST(MaterialTable, APorousInteractionReadsTheGrainsAndTheirDrag) {
  const MaterialTable t = withInteractions(
      "water-sand { type porous; porosity 0.35; grainDiameter 0.008; ergun (180 1.8); }");
  const SoilWaterInteraction c = t.interactionOf(0);
  EXPECT_EQ(c.coupling, Coupling::Porous);
  EXPECT_DOUBLE_EQ(c.drag.porosity, 0.35);
  EXPECT_DOUBLE_EQ(c.drag.grainDiameter, 0.008);
  EXPECT_DOUBLE_EQ(c.drag.dynamicViscosity, 1.0e-3);
  EXPECT_DOUBLE_EQ(c.drag.viscousCoefficient, 180.0);
  EXPECT_DOUBLE_EQ(c.drag.inertialCoefficient, 1.8);
  EXPECT_EQ(withInteractions("").interactionOf(0).coupling, Coupling::VirtualProperties);
  const std::pair<const char*, const char*> bad[] = {
      {"water-sand { type porous; grainDiameter 0.008; }", "porosity"},
      {"water-sand { type porous; porosity 1.2; grainDiameter 0.008; }", "(0, 1)"},
      {"water-sand { type porous; porosity 0.4; }", "grainDiameter"},
      {"water-sand { type porous; porosity 0.4; grainDiameter 0.008; ergun (150); }", "ergun"},
      {"water-sand { type porous; porosity 0.4; grainDiameter 0.008; stress total; }", "stress"},
  };
  for (const auto& [text, expected] : bad) {
    const std::string m = test::inputErrorOf([&] { withInteractions(text); });
    EXPECT_NE(m.find(expected), std::string::npos) << text << ": " << m;
  }
}

// The `type` picks the model; each describes itself for the run log.
TEST(MaterialTable, TypeCreatesItsModelWhichDescribesItself) {
  const Dictionary d = Dictionary::fromString(
      "water { type water; c0 20; } sand { type druckerPrager; rho 2000; E 1e7; nu 0.3; phi 30; }",
      "constant/materials");
  const MaterialTable t = MaterialTable::fromDictionary(d);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].role(), Role::Water);
  EXPECT_EQ(t[1].role(), Role::Soil);
  EXPECT_TRUE(std::holds_alternative<DruckerPragerBui2008>(t[1].soil()));
  std::ostringstream water, sand;
  t[0].describe(water);
  t[1].describe(sand);
  EXPECT_EQ(water.str().rfind("water, rho0 1000, c0 20, gamma 7", 0), 0u) << water.str();
  EXPECT_EQ(sand.str().rfind("Drucker-Prager, rho 2000, E 1e+07, nu 0.3", 0), 0u) << sand.str();
}

} // namespace
} // namespace sph
