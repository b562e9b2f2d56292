#include "parallel/CaseGrid.hpp"

#include "support/InputErrorOf.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include <unistd.h>

namespace sph {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

class CaseGridTest : public ::testing::Test {
protected:
  void SetUp() override {
    root = fs::temp_directory_path() /
           ("sphCaseGridTest-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root / "system");
    fs::create_directories(root / "constant");
    write("constant/materials", "water { type water; rho0 1000; c0 30; gamma 7; }");
    // 10 x 5 water particles of spacing 0.1 m (mass rho0 dp^2) in [0, 1] x [0, 0.5].
    p.resize(50);
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.position[i] = Vec<2>((i % 10 + 0.5) * 0.1, (i / 10 + 0.5) * 0.1);
      p.mass[i] = 1000 * 0.01;
      p.density[i] = 1000;
      p.id[i] = i;
    }
    p.owned = p.size();
    p.materialNames = {"water"};
  }
  void TearDown() override { fs::remove_all(root); }

  void write(const std::string& file, const std::string& text) {
    std::ofstream(root / file) << text;
  }

  fs::path root;
  ParticleSet<2> p;
};

TEST_F(CaseGridTest, TheSolversGridOverControlDictsDomain) {
  write("system/controlDict", "endTime 1; writeInterval 0.1; hFactor 1; dp 0.125; "
                              "domain { min (-1 -1); max (3 2); }");
  const CaseGrid<2> g = caseGrid<2>(CaseDirectory(root), p);
  EXPECT_DOUBLE_EQ(g.dp, 0.125);
  EXPECT_DOUBLE_EQ(g.h, 0.125);
  EXPECT_EQ(g.cells.lo(), Vec<2>(-1, -1));
  EXPECT_EQ(g.cells.hi(), Vec<2>(3, 2));
  // Cells of 2h = 0.25 m: 16 over 4 m, 12 over 3 m, and the padding ring.
  EXPECT_EQ(g.cells.dims()[0], 16 + 2);
  EXPECT_EQ(g.cells.dims()[1], 12 + 2);
  EXPECT_EQ(p.size(), 50u); // the particles are given back
  // A cell's centre lies in the cell.
  const std::uint32_t c = g.cells.cellOf(p.position[17]);
  EXPECT_EQ(g.cells.cellOf(g.cells.centre(c)), c);
}

TEST_F(CaseGridTest, TheParticlesBoxGrownWithoutADomain) {
  write("system/controlDict", "endTime 1; writeInterval 0.1;");
  const CaseGrid<2> g = caseGrid<2>(CaseDirectory(root), p);
  EXPECT_NEAR(g.dp, 0.1, 1e-12); // from the particle volumes m / rho0
  EXPECT_NEAR(g.h, 0.12, 1e-12); // hFactor 1.2 by default
  // resolveCase's margin: half the box (0.45, 0.2) and four supports (8 h).
  EXPECT_NEAR(g.cells.lo()[0], 0.05 - 0.45 - 8 * g.h, 1e-12);
  EXPECT_NEAR(g.cells.hi()[1], 0.45 + 0.2 + 8 * g.h, 1e-12);
}

TEST_F(CaseGridTest, BadInputIsNamed) {
  write("system/controlDict", "endTime 1; writeInterval 0.1; domain { min (0.2 0); max (3 2); }");
  EXPECT_THAT(test::inputErrorOf([&] { caseGrid<2>(CaseDirectory(root), p); }),
              HasSubstr("outside the domain"));
  EXPECT_EQ(p.size(), 50u); // given back on an error too
  write("system/controlDict", "endTime 1; writeInterval 0.1; hFactr 1.5;");
  EXPECT_THAT(test::inputErrorOf([&] { caseGrid<2>(CaseDirectory(root), p); }),
              AllOf(HasSubstr("controlDict"), HasSubstr("hFactr")));
  write("system/controlDict", "endTime 1; writeInterval 0.1;");
  ParticleSet<2> none;
  none.materialNames = {"water"};
  EXPECT_THAT(test::inputErrorOf([&] { caseGrid<2>(CaseDirectory(root), none); }),
              HasSubstr("no particles"));
  p.materialNames = {"sand"};
  EXPECT_THAT(test::inputErrorOf([&] { caseGrid<2>(CaseDirectory(root), p); }), HasSubstr("sand"));
}

} // namespace
} // namespace sph
