#include "io/VtkOutputSize.hpp"

#include "support/InputErrorOf.hpp"

#include <gtest/gtest.h>

using namespace sph;

TEST(VtkOutputSize, SumsTheTimesOnDiskAndTakesTheLargestInMemory) {
  std::vector<ParticleFileInfo> times(3);
  times[0].count = 100;
  times[1].count = 300;
  times[2].count = 200;
  const VtkOutputSize s = vtkOutputSize(times);
  EXPECT_DOUBLE_EQ(s.diskBytes, 600 * vtpBytesPerParticle);
  EXPECT_DOUBLE_EQ(s.memoryBytes, 300 * vtkConvertBytesPerParticle);
}

TEST(VtkOutputSize, OutputBeyondTheFreeDiskOrMemoryIsRefused) {
  const VtkOutputSize s{2e12, 1e9};
  std::string e = test::inputErrorOf([&] { requireVtkOutputFits(s, "case/VTK", 1e11, 8e9); });
  EXPECT_NE(e.find("case/VTK: the selected times make about 2 TB"), std::string::npos) << e;
  EXPECT_NE(e.find("100 GB free"), std::string::npos) << e;
  EXPECT_NE(e.find("-force"), std::string::npos) << e;
  e = test::inputErrorOf([&] { requireVtkOutputFits({1e9, 2e10}, "case/VTK", 1e11, 8e9); });
  EXPECT_NE(e.find("needs about 20 GB"), std::string::npos) << e;
  requireVtkOutputFits({1e9, 1e9}, "case/VTK", 1e11, 8e9);
}
