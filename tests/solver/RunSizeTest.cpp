#include "solver/RunSize.hpp"

#include "support/InputErrorOf.hpp"

#include <gtest/gtest.h>

using namespace sph;

TEST(RunSize, ARunThatDoesNotFitNamesTheFileTheFigureAndForce) {
  ParticleFileInfo info;
  info.dimension = 3;
  info.count = 50'000'000;
  const std::string e = test::inputErrorOf([&] { requireRunFits(info, "case/0/particles", 16e9); });
  EXPECT_NE(e.find("case/0/particles: 50000000 particles (3D) needs about"), std::string::npos)
      << e;
  EXPECT_NE(e.find("16 GB available"), std::string::npos) << e;
  EXPECT_NE(e.find("-force"), std::string::npos) << e;
  info.count = 1000;
  requireRunFits(info, "case/0/particles", 16e9);
}
