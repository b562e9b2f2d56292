// sphSafetyFactor: the factor of safety of a slope by strength reduction (eq. 14,
// share/docs/sphSafetyFactor.md): trials run in memory from the case's start time at a trial SRF;
// bisection on SRF between a standing srfLow and a failing srfHigh (system/safetyFactorDict).
#include "io/Dictionary.hpp"
#include "io/ToolCommandLine.hpp"
#include "materials/MaterialTable.hpp"
#include "solver/Simulation.hpp"
#include "stability/SafetyFactorSettings.hpp"
#include "stability/SlopeTrial.hpp"
#include "stability/SrfBisection.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace {

using namespace sph;

/// The verdict of a trial and the log line / trials.dat row that records it.
class TrialLog {
public:
  TrialLog(const std::filesystem::path& file, double threshold) : threshold_(threshold) {
    std::filesystem::create_directories(file.parent_path());
    out_.open(file);
    if (!out_) throw InputError(file.string() + ": cannot write");
    out_ << "# sphSafetyFactor trials: SRF, max soil displacement from the start, max soil\n"
         << "# displacement relative to the reference (srfLow) run, verdict, wall time.\n"
         << "# A trial fails when its relative displacement (the reference run: its own\n"
         << "# displacement) reaches the threshold " << threshold << " m, or the run stops.\n"
         << "# trial  SRF  maxDisplacement[m]  relativeDisplacement[m]  verdict  reachedTime[s]"
            "  wallTime[s]\n";
  }

  /// Classifies and records one trial; returns whether the slope stands.
  bool record(const SlopeTrial& t, const SlopeTrial* reference) {
    const double absolute = maxDisplacement(t.soil);
    const double relative = reference ? maxRelativeDisplacement(t.soil, reference->soil) : absolute;
    const bool stands = t.stopped.empty() && relative < threshold_;
    ++count_;
    char line[256];
    std::snprintf(line, sizeof line, "%-5d  %.6g  %.6g  %.6g  %s  %.6g  %.4g", count_, t.srf,
                  absolute, relative, stands ? "stands" : "fails", t.reachedTime, t.wallSeconds);
    out_ << line << std::endl;
    std::cout << "trial " << line << (t.stopped.empty() ? "" : "  (run stopped: " + t.stopped + ")")
              << std::endl;
    return stands;
  }

  void comment(const std::string& text) {
    out_ << "# " << text << std::endl;
    std::cout << text << std::endl;
  }

private:
  std::ofstream out_;
  double threshold_;
  int count_ = 0;
};

void requireSoil(const CaseDirectory& caseDir) {
  const auto file = caseDir.constantFile("materials");
  const MaterialTable materials = MaterialTable::fromFile(file);
  for (const Material& m : materials.all())
    if (m.role() == Role::Soil) return;
  throw InputError(file.string() +
                   ": no soil material (type druckerPrager): strength reduction needs one");
}

} // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  return sph::runTool("sphSafetyFactor", [&]() {
    sph::ToolCommandLine cl("sphSafetyFactor",
                            "Finds a slope's factor of safety by bisection on the strength "
                            "reduction factor (system/safetyFactorDict); writes "
                            "postProcessing/safetyFactor/<startTime>/trials.dat.");
    cl.addOptions()("srf", po::value<double>()->value_name("S"),
                    "one trial at SRF S (after the srfLow reference run) instead of the "
                    "bisection");
    cl.addThreadsOption();
    if (!cl.parse(argc, argv)) return 0;
    const sph::CaseDirectory caseDir = cl.caseDirectory();
    const sph::RunControl control = sph::RunControl::fromDictionary(
        sph::Dictionary::fromFile(caseDir.systemFile("controlDict")));
    const sph::TimeDirectory start = sph::startTimeDirectory(caseDir, control);
    const auto settings =
        sph::SafetyFactorSettings::fromFile(caseDir.systemFile("safetyFactorDict"), start.value);
    double single = 0;
    if (cl.has("srf")) {
      single = cl.get<double>("srf");
      if (!(single > 0)) throw sph::InputError("-srf must be > 0");
    }
    requireSoil(caseDir);

    // The reference run at srfLow fixes the height (and so the threshold) and the baseline.
    std::cout << "sphSafetyFactor  case " << caseDir.root().string()
              << ", trials to t = " << settings.endTime << " s, damping " << settings.damping
              << " 1/s" << std::endl;
    const sph::SlopeCase slope(caseDir, settings);
    const sph::SlopeTrial reference = slope.run(settings.srfLow);
    const int dim = slope.dimension();
    const double height =
        settings.height > 0 ? settings.height : sph::soilHeight(reference.soil, reference.dp, dim);
    const double threshold = settings.displacementThreshold * height;
    const auto file =
        caseDir.root() / "postProcessing" / "safetyFactor" / start.name / "trials.dat";
    TrialLog log(file, threshold);
    log.comment("slope height " + std::to_string(height) + " m, threshold " +
                std::to_string(threshold) + " m (" +
                std::to_string(settings.displacementThreshold) + " H)");
    if (!log.record(reference, nullptr))
      throw sph::RunError(
          "the slope does not stand at srfLow = " + std::to_string(settings.srfLow) + " (" +
          file.string() + "): lower srfLow in " + caseDir.systemFile("safetyFactorDict").string());
    const auto trial = [&](double srf) { return log.record(slope.run(srf), &reference); };
    if (single > 0) {
      trial(single);
      return 0;
    }
    if (trial(settings.srfHigh))
      throw sph::RunError("the slope stands at srfHigh = " + std::to_string(settings.srfHigh) +
                          " (" + file.string() + "): raise srfHigh in " +
                          caseDir.systemFile("safetyFactorDict").string());
    const sph::SrfBracket b =
        sph::bisectSrf(settings.srfLow, settings.srfHigh, settings.tolerance, trial);
    char line[160];
    std::snprintf(line, sizeof line, "factorOfSafety %.4g  bracket %.4g %.4g  (%d trials)",
                  b.factorOfSafety(), b.low, b.high, b.trials + 2);
    log.comment(line);
    return 0;
  });
}
