#include "generate/GenerationEstimate.hpp"

#include "io/Dictionary.hpp"
#include "support/InputErrorOf.hpp"

#include <gtest/gtest.h>

using namespace sph;

namespace {

GenerateSettings settings(const std::string& dp) {
  const Dictionary d = Dictionary::fromString(
      "geometry \"g.geo\";\ndimension 2;\ndp " + dp +
          ";\nregions { water { material water; } tank { wall tank; } air ignore; }\n",
      "system/generateDict");
  return readGenerateSettings(d, "/tmp");
}

GeometryMesh survey() {
  GeometryMesh m;
  m.groups = {{"water", 2, 1, 3, {}, 0.5}, {"tank", 1, 2, 2, {}, 3.0}, {"air", 2, 3, 3, {}, 9.0}};
  return m;
}

} // namespace

TEST(GenerationEstimate, CountsRegionCellsAndWallLayers) {
  const GenerationEstimate e = estimateGeneration(settings("0.01"), survey(), 2);
  // 0.5 m^2 / 1e-4 m^2 = 5000 water; 3 layers (hFactor 1.2) x 3 m / 0.01 m = 900 wall.
  EXPECT_NEAR(e.particles, 5900, 1e-6);
  EXPECT_NEAR(e.bytes, 5900 * generateBytesPerParticle(2), 1e-6);
  EXPECT_EQ(e.parts, "water 0.5 m^2, tank 3 layers along 3 m");
}

TEST(GenerationEstimate, ARefusalNamesDpItsLineTheFigureAndForce) {
  const GenerateSettings s = settings("1e-7");
  const GenerationEstimate e = estimateGeneration(s, survey(), 2);
  EXPECT_NEAR(e.particles, 0.5e14 + 9e7, 1e3);
  const std::string m = test::inputErrorOf([&] { requireGenerationFits(e, s, 8e9); });
  EXPECT_NE(m.find("system/generateDict:3: key 'dp'"), std::string::npos) << m;
  EXPECT_NE(m.find("5e+13 particles"), std::string::npos) << m;
  EXPECT_NE(m.find("8 GB available"), std::string::npos) << m;
  EXPECT_NE(m.find("-force"), std::string::npos) << m;
  requireGenerationFits(estimateGeneration(settings("0.01"), survey(), 2), s, 8e9);
}

TEST(GenerationEstimate, AutomaticMeshSizeFollowsDpUntilTheExtentBoundsIt) {
  GeometryMesh m;
  m.nodes = {Vec3(0, 0, 0), Vec3(10, 2, 0)};
  EXPECT_DOUBLE_EQ(automaticMeshSize(0.1, m, 2), 0.2);
  EXPECT_DOUBLE_EQ(automaticMeshSize(1e-5, m, 2), 10.0 / 1000);
  EXPECT_DOUBLE_EQ(automaticMeshSize(1e-5, m, 3), 10.0 / 40);
}
