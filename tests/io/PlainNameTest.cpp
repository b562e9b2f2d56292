#include "io/PlainName.hpp"

#include "io/Dictionary.hpp"
#include "support/InputErrorOf.hpp"

#include <gtest/gtest.h>

using namespace sph;

TEST(PlainName, AcceptsLettersDigitsAndUnderscoreDashDot) {
  for (const char* name : {"gauge1", "wave_gauge-2", "soil.v2", "A", "t0.5"})
    EXPECT_TRUE(isPlainName(name)) << name;
}

TEST(PlainName, RefusesPathsAndOddCharacters) {
  for (const char* name : {"", ".", "..", "../../escaped", "a/b", "/abs", "a\\b", "a..b", "a b",
                           "wall:tank", "x\n", "~", "$HOME"})
    EXPECT_FALSE(isPlainName(name)) << name;
  EXPECT_FALSE(isPlainName(std::string(256, 'a')));
  EXPECT_EQ(plainNameProblem("a/b"), "holds a path separator");
  EXPECT_EQ(plainNameProblem("x..y"), "holds '..'");
}

TEST(PlainName, AKeyThatIsNoPlainNameNamesFileLineAndKey) {
  const Dictionary d =
      Dictionary::fromString("ok { }\n\n\"../../escaped\" { type points; }\n", "system/probeDict");
  requirePlainKey(d, "ok", "probe");
  const std::string e = test::inputErrorOf([&] { requirePlainKey(d, "../../escaped", "probe"); });
  EXPECT_NE(e.find("system/probeDict:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("'../../escaped'"), std::string::npos) << e;
  EXPECT_NE(e.find("probe name"), std::string::npos) << e;
}

TEST(PlainName, AValueThatIsNoPlainNameNamesItsKey) {
  const Dictionary d = Dictionary::fromString("\nwall \"../x\";\n", "system/generateDict");
  const std::string e =
      test::inputErrorOf([&] { requirePlainValue(d, "wall", "../x", "wall patch"); });
  EXPECT_NE(e.find("system/generateDict:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("'wall'"), std::string::npos) << e;
}
