#include "generate/GenerationProgress.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <thread>

using namespace sph;

TEST(GenerationProgress, QuietForAShortGeneration) {
  std::ostringstream out;
  {
    GenerationProgress p(out, 30, 1);
    p.stage("meshing");
    p.stage("filling");
    p.fraction(0.5);
  }
  EXPECT_EQ(out.str(), "");
}

TEST(GenerationProgress, ALongOneNamesItsStageAndTheTimeLeft) {
  std::ostringstream out;
  {
    GenerationProgress p(out, 0.05, 10);
    p.stage("filling");
    p.fraction(0.25);
    std::this_thread::sleep_for(std::chrono::milliseconds(600));
    const std::string line = p.line();
    EXPECT_NE(line.find("sphGenerate: "), std::string::npos) << line;
    EXPECT_NE(line.find("filling 25%, about "), std::string::npos) << line;
    EXPECT_NE(line.find(" s left"), std::string::npos) << line;
    p.stage("writing");
    EXPECT_NE(p.line().find("writing ("), std::string::npos) << p.line();
  }
  EXPECT_NE(out.str().find("filling 25%"), std::string::npos) << out.str();
}
