#include "probes/GnuplotPlot.hpp"

#include "probes/CsvTable.hpp"
#include "probes/ProbeFixture.hpp"
#include "probes/Snapshot.hpp"
#include "probes/SurfaceFront.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

namespace sph {
namespace {

TEST(ProbeCsv, CommentsHeaderAndBreaks) {
  const auto dir = test::freshFolder("csv");
  test::writeText(dir / "r.csv", "# Martin & Moyce 1952\nT, Z\n0, 1\n1.5, 1.4\n\n2;3\n");
  const CsvTable t = CsvTable::read(dir / "r.csv");
  EXPECT_EQ(t.header, (std::vector<std::string>{"T", "Z"}));
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[1], (std::vector<double>{1.5, 1.4}));
  EXPECT_TRUE(t.rows[2].empty());
  test::writeText(dir / "bad.csv", "T,Z\n0,1\n1,x\n");
  EXPECT_THROW(CsvTable::read(dir / "bad.csv"), InputError);
  std::filesystem::remove_all(dir);
}

// A dam-break front probe with a reference, plotted; and snapshots.
class ProbePlot : public ::testing::Test {
protected:
  void SetUp() override {
    dir = test::freshFolder("plot");
    test::writeText(dir / "reference/front.csv", "# ref\nT,Z\n0,1\n1,1.2\n2,1.8\n");
    p.materialNames = {"water", "wall:tank"};
    test::addBlock<2>(p, 0, Role::Water, {0, 0}, {1, 0}, {0, 1}, 10, 10, 0.02, 1000);
    test::addBlock<2>(p, 1, Role::Wall, {0, -0.06}, {1, 0}, {0, 1}, 20, 3, 0.02, 1000);
  }
  void TearDown() override {
    unsetenv("SPH_GNUPLOT");
    std::filesystem::remove_all(dir);
  }
  void frontRun(std::ostream& log) {
    const Dictionary d = Dictionary::fromString(
        "type surfaceFront; phase water; direction (1 0); normalise { length 0.2; } "
        "reference \"reference/front.csv\"; plot yes;");
    ProbeContext c = test::contextIn(dir);
    c.log = &log;
    SurfaceFront<2> f("front", d, c);
    d.checkUnknownKeys();
    for (int k = 0; k < 5; ++k) {
      for (auto& x : p.position)
        if (x[0] > 0.15) x[0] += 0.01;
      f.sample(test::viewOf(p, 0.02, 0.05 * k));
    }
    f.end();
  }
  std::filesystem::path dir;
  ParticleSet<2> p;
};

TEST_F(ProbePlot, MissingGnuplotIsAWarningNotACrash) {
  setenv("SPH_GNUPLOT", "/nonexistent/gnuplot", 1);
  std::ostringstream log;
  frontRun(log);
  EXPECT_NE(log.str().find("warning: gnuplot not found"), std::string::npos) << log.str();
  EXPECT_TRUE(std::filesystem::exists(dir / "postProcessing/front/frontNormalised.gp"));
  EXPECT_FALSE(std::filesystem::exists(dir / "postProcessing/front/frontNormalised.png"));
}

TEST_F(ProbePlot, PlotsAndSnapshotsArePngs) {
  if (findGnuplot().empty()) GTEST_SKIP() << "gnuplot is not installed";
  std::ostringstream log;
  frontRun(log);
  EXPECT_EQ(log.str(), "");
  for (const char* png : {"front.png", "frontVelocity.png", "frontNormalised.png"})
    EXPECT_GT(std::filesystem::file_size(dir / "postProcessing/front" / png), 1000u) << png;
  for (const char* colour : {"phase", "pressure"}) {
    SnapshotSettings s;
    s.colour = colour;
    const auto png = drawSnapshot<2>(p, 0.2, 0.02, s, dir / "postProcessing/snapshots", log);
    EXPECT_GT(std::filesystem::file_size(png), 1000u) << log.str();
  }
}

TEST_F(ProbePlot, ASnapshotWindowDrawsOnlyItsPart) {
  // The water block spans x 0-0.2 m on its 0.02 m lattice (10 columns), the walls 0-0.4 m: a
  // window over x 0-0.1 keeps the columns within dp of it, six of water and six of wall (x 0.01 to
  // 0.11 m).
  const Dictionary d =
      Dictionary::fromString("colour phase; window { min (0 -0.1); max (0.1 0.3); }");
  const SnapshotSettings s = SnapshotSettings::fromDictionary(d, dir);
  d.checkUnknownKeys();
  ASSERT_TRUE(s.window);
  std::ostringstream log;
  drawSnapshot<2>(p, 0.2, 0.02, s, dir / "postProcessing/snapshots", log);
  std::ifstream data(dir / "postProcessing/snapshots/0.2_phase.dat");
  std::string line;
  int rows = 0;
  while (std::getline(data, line))
    if (!line.empty() && line[0] != '#') {
      ++rows;
      EXPECT_LE(std::stod(line), 0.12) << line;
    }
  EXPECT_EQ(rows, 6 * 10 + 6 * 3);
  std::ifstream gp(dir / "postProcessing/snapshots/0.2_phase.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), {});
  EXPECT_NE(script.find("set xrange [0:0.1]"), std::string::npos) << script;
  for (const char* bad : {"window { min (0 0); max (0 1); }", "window { min (0 0 0); max (1 1); }",
                          "window { min (0 0); }"})
    EXPECT_THROW(SnapshotSettings::fromDictionary(Dictionary::fromString(bad), dir), InputError)
        << bad;
}

} // namespace
} // namespace sph
