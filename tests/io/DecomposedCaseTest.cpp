#include "io/DecomposedCase.hpp"

#include "io/ParticleFile.hpp"
#include "support/InputErrorOf.hpp"
#include "support/RandomParticles.hpp"
#include "support/TankCase.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>


namespace sph {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

class DecomposedCaseTest : public ::testing::Test {
protected:
  void SetUp() override {
    root = test::freshFolder(std::string("DecomposedCase-") +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(root / "system");
  }

  void writeTime(const std::string& processor, const std::string& time) {
    writeParticles(root / processor / time / "particles",
                   test::randomParticles<2>(4, 0, 1, {"water"}), std::stod(time), 0);
  }

  fs::path root;
};

TEST_F(DecomposedCaseTest, ProcessorsInOrderAndTheTimesAllHold) {
  EXPECT_TRUE(decomposedCase(CaseDirectory(root)).empty());
  for (const std::string p :
       {"processor0", "processor1", "processor10", "processor2", "processor3", "processor4",
        "processor5", "processor6", "processor7", "processor8", "processor9"}) {
    writeTime(p, "0");
    writeTime(p, "0.1");
  }
  writeTime("processor3", "0.2"); // a run stopped while writing
  fs::create_directories(root / "processors");
  fs::create_directories(root / "processor01");
  const DecomposedCase d = decomposedCase(CaseDirectory(root));
  ASSERT_EQ(d.processors.size(), 11u);
  EXPECT_EQ(d.processors[10].filename(), "processor10");
  EXPECT_EQ(d.processors[2].filename(), "processor2");
  ASSERT_EQ(d.times.size(), 2u);
  EXPECT_EQ(d.times[1].name, "0.1");
  EXPECT_EQ(d.particles(4, d.times[1]), root / "processor4" / "0.1" / "particles");
  EXPECT_THAT(d.incompleteTimes, ElementsAre("0.2"));
  EXPECT_EQ(processorDirectories(CaseDirectory(root)).size(), 11u);
}

TEST_F(DecomposedCaseTest, AGapInTheNumbersIsNamed) {
  writeTime("processor0", "0");
  writeTime("processor2", "0");
  EXPECT_THAT(test::inputErrorOf([&] { decomposedCase(CaseDirectory(root)); }),
              AllOf(HasSubstr("processor1 is missing"), HasSubstr("processor2")));
  EXPECT_EQ(processorDirectories(CaseDirectory(root)).size(), 2u);
}

TEST_F(DecomposedCaseTest, AToolsCaseWarnsOfIncompleteTimesAndNeedsOneComplete) {
  std::ostringstream out;
  EXPECT_THAT(test::inputErrorOf([&] { readableDecomposedCase(CaseDirectory(root), out); }),
              HasSubstr("has no processor folders (run sphDecompose first)"));
  writeTime("processor0", "0");
  writeTime("processor1", "0.1");
  EXPECT_THAT(test::inputErrorOf([&] { readableDecomposedCase(CaseDirectory(root), out); }),
              HasSubstr("no time is held by all 2 processor folders"));
  writeTime("processor1", "0");
  out.str("");
  const DecomposedCase d = readableDecomposedCase(CaseDirectory(root), out);
  ASSERT_EQ(d.times.size(), 1u);
  EXPECT_EQ(out.str(), "warning: time 0.1 is not in every processor folder: left out\n");
}

} // namespace
} // namespace sph
