#include "parallel/DecomposeSettings.hpp"

#include "io/Dictionary.hpp"
#include "support/InputErrorOf.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace sph {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

DecomposeSettings read(const std::string& text) {
  return DecomposeSettings::fromDictionary(Dictionary::fromString(text, "system/decomposeParDict"));
}

std::string errorOf(const std::string& text) {
  return test::inputErrorOf([&] { read(text); });
}

auto names(const std::string& key) {
  return AllOf(HasSubstr("system/decomposeParDict"), HasSubstr("'" + key + "'"));
}

TEST(DecomposeSettings, ReadsKeysAndDefaults) {
  const DecomposeSettings s = read("numberOfSubdomains 4;");
  EXPECT_EQ(s.numberOfSubdomains, 4);
  EXPECT_EQ(s.method, PartitionMethod::RecursiveCoordinateBisection);
  EXPECT_DOUBLE_EQ(s.weights[Role::Water], 1.0);
  EXPECT_DOUBLE_EQ(s.weights[Role::Soil], 1.0);
  EXPECT_DOUBLE_EQ(s.weights[Role::Wall], 1.0);
  EXPECT_DOUBLE_EQ(s.weights.wallFar, KindWeights::kWallFar); // a far wall's measured cost
  EXPECT_FALSE(s.rebalance); // no balance { }: the run keeps sphDecompose's partition
  EXPECT_EQ(s.balanceInterval, 100);
  EXPECT_DOUBLE_EQ(s.balanceThreshold, 1.1);

  const DecomposeSettings t = read("FoamFile { version 2.0; format ascii; class dictionary; "
                                   "object decomposeParDict; }\n"
                                   "numberOfSubdomains 8; method hsfc;\n"
                                   "weights { water 1; soil 1.3; wall 0.3; }\n"
                                   "balance { interval 50; threshold 1.2; }");
  EXPECT_EQ(t.numberOfSubdomains, 8);
  EXPECT_EQ(t.method, PartitionMethod::HilbertSpaceFillingCurve);
  EXPECT_DOUBLE_EQ(t.weights[Role::Soil], 1.3);
  EXPECT_DOUBLE_EQ(t.weights[Role::Wall], 0.3);
  EXPECT_DOUBLE_EQ(t.weights.wallFar, KindWeights::kWallFar);
  EXPECT_TRUE(t.rebalance);
  EXPECT_EQ(t.balanceInterval, 50);
  EXPECT_DOUBLE_EQ(t.balanceThreshold, 1.2);
  EXPECT_EQ(methodName(t.method), "hsfc");
}

TEST(DecomposeSettings, AFarWallWeighsWallFarAtMostWall) {
  const DecomposeSettings s = read("numberOfSubdomains 2; weights { wall 0.3; wallFar 0.1; }");
  EXPECT_DOUBLE_EQ(s.weights.wallFar, 0.1);
  EXPECT_DOUBLE_EQ(s.weights.of(Role::Wall, false), 0.1);
  EXPECT_DOUBLE_EQ(s.weights.of(Role::Wall, true), 0.3);
  EXPECT_DOUBLE_EQ(s.weights.of(Role::Water, false), 1.0); // only walls are skipped
  // Walls lighter than the default far wall: a far wall takes theirs.
  EXPECT_DOUBLE_EQ(read("numberOfSubdomains 2; weights { wall 0.02; }").weights.wallFar, 0.02);
  EXPECT_THAT(errorOf("numberOfSubdomains 2; weights { wallFar -0.1; }"), names("wallFar"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; weights { wallFar 0; }"), names("wallFar"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; weights { wall 0.3; wallFar 0.5; }"),
              AllOf(names("wallFar"), HasSubstr("must not exceed wall")));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; weights { wallfar 0.05; }"), names("wallfar"));
}

TEST(DecomposeSettings, BadInputNamesFileAndKey) {
  EXPECT_THAT(errorOf("method rcb;"), names("numberOfSubdomains"));
  EXPECT_THAT(errorOf("numberOfSubdomains 0;"), names("numberOfSubdomains"));
  EXPECT_THAT(errorOf("numberOfSubdomains four;"), names("numberOfSubdomains"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; method scotch;"), names("method"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; method rbc;"), HasSubstr("rcb"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; weights { soil 0; }"), names("soil"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; weights { wall -1; }"), names("wall"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; weights { sand 1; }"), names("sand"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; weights 1;"), names("weights"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; balance { interval 0; }"), names("interval"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; balance { threshold 0.9; }"), names("threshold"));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; balance { treshold 1.2; }"),
              AllOf(names("treshold"), HasSubstr("threshold")));
  EXPECT_THAT(errorOf("numberOfSubdomains 2; simpleCoeffs { n (2 1 1); }"), names("simpleCoeffs"));
}

} // namespace
} // namespace sph
