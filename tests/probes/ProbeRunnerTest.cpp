#include "probes/ProbeRunner.hpp"

#include "io/Dictionary.hpp"
#include "probes/Probe.hpp"
#include "probes/ProbeOutput.hpp"
#include "solver/Simulation.hpp"
#include "support/TankCase.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace sph {
namespace {

// The same four probes, under names with a suffix.
std::string probeBlock(const std::string& suffix) {
  return "gauges" + suffix +
         " { type waveGauge; phase water; locations (0.1 0.25); interval 0.01; }\n"
         "probes" +
         suffix +
         " { type points; fields (p U rho stress); points ((0.15 0.1) (0.05 0.2)); interval 0.01; "
         "}\n"
         "front" +
         suffix +
         " { type surfaceFront; phase water; direction (1 0); normalise { length 0.3; } interval "
         "0.01; }\n"
         "bed" +
         suffix +
         " { type slideProfile; phase water; slope { origin (0 0); direction (1 0); }"
         " positions (0.1 0.2); interval 0.01; }\n";
}

TEST(ProbeRunner, InRunAndPostProcessedProbesAgreeAtWrittenTimes) {
  test::TankSpec spec;
  spec.waterWidth = 0.3;
  spec.waterHeight = 0.3;
  spec.width = 0.6;
  spec.height = 0.4;
  spec.dp = 0.02;
  spec.endTime = 0.1;
  spec.writeInterval = 0.05;
  spec.extraControl = "functions {\n" + probeBlock("") + "}\n";
  const auto dir = test::writeTankCase("probeAgree", spec);
  test::writeText(dir / "system/probeDict", probeBlock("Post"));
  CaseDirectory caseDir(dir);
  {
    std::ostringstream log;
    SolveOptions o;
    o.functions = probeFunctions();
    Simulation<2> sim(caseDir, log, o); // the solver's checkUnknownKeys passes on functions
    sim.run();
  }
  std::ostringstream log;
  runProbes(caseDir, caseDir.times(), {}, log);

  const std::vector<std::pair<std::string, std::string>> files{
      {"gauges", "eta"},    {"probes", "p"},    {"probes", "U"},      {"probes", "rho"},
      {"probes", "stress"}, {"front", "front"}, {"bed", "thickness"}, {"bed", "front"}};
  for (const auto& [name, field] : files) {
    const auto inRun = readProbeFile(dir / "postProcessing" / name / "0" / (field + ".dat"));
    const auto post =
        readProbeFile(dir / "postProcessing" / (name + "Post") / "0" / (field + ".dat"));
    ASSERT_EQ(post.size(), 3u) << name << "/" << field;   // times 0 0.05 0.1
    EXPECT_GE(inRun.size(), 11u) << name << "/" << field; // every 0.01 s
    for (const auto& row : post) {
      const std::vector<double>* match = nullptr;
      for (const auto& r : inRun)
        if (std::abs(r[0] - row[0]) < 1e-12) match = &r;
      ASSERT_NE(match, nullptr) << name << "/" << field << ": no in-run sample at " << row[0];
      ASSERT_EQ(match->size(), row.size());
      for (std::size_t k = 1; k < row.size(); ++k) {
        if (std::isnan(row[k]))
          EXPECT_TRUE(std::isnan((*match)[k]));
        else
          EXPECT_EQ((*match)[k], row[k]) << name << "/" << field << " t " << row[0] << " col " << k;
      }
    }
  }
  // The tank's water stays near its initial height at the gauge.
  const auto eta = readProbeFile(dir / "postProcessing/gauges/0/eta.dat");
  EXPECT_NEAR(eta.front()[1], 0.3, spec.dp / 10);
  std::filesystem::remove_all(dir);
}

TEST(ProbeRunner, UnknownKeyInAProbeIsReportedWithSuggestion) {
  test::TankSpec spec;
  spec.waterWidth = spec.waterHeight = 0.1;
  spec.width = spec.height = 0.2;
  spec.dp = 0.05;
  const auto dir = test::writeTankCase("probeUnknownKey", spec);
  test::writeText(dir / "system/probeDict",
                  "g { type waveGauge; phase water; locations (0.05); stilWaterLevel 0.1; }\n");
  std::ostringstream log;
  try {
    runProbes(CaseDirectory(dir), CaseDirectory(dir).times(), {}, log);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'stillWaterLevel'"), std::string::npos)
        << e.what();
  }
  // A controlDict-style dictionary: probes from its functions, other keys ignored.
  test::writeText(
      dir / "system/other",
      "endTime 1;\nfunctions { g { type waveGauge; phase water; locations (0.05); } }\n");
  ProbeRunOptions o;
  o.dict = "system/other";
  runProbes(CaseDirectory(dir), CaseDirectory(dir).times(), o, log);
  EXPECT_TRUE(std::filesystem::exists(dir / "postProcessing/g/0/eta.dat"));
  std::filesystem::remove_all(dir);
}

TEST(ProbeRunner, DpFromParticleVolumesAsTheSolverTakesIt) {
  test::TankSpec spec;
  spec.waterWidth = spec.waterHeight = 0.1;
  spec.width = spec.height = 0.2;
  spec.dp = 0.025;
  const auto dir = test::writeTankCase("probeDp", spec);
  const ProbeKernel k = readProbeKernel<2>(CaseDirectory(dir));
  std::ostringstream log;
  Simulation<2> sim(CaseDirectory(dir), log);
  EXPECT_EQ(k.h, sim.smoothingLength());
  EXPECT_NEAR(k.dp, 0.025, 1e-4); // the bottom particle's m / rho0: slightly compressed
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace sph
