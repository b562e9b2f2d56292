#pragma once
// What every probe shares: its name, sampling interval, output folder, files and plots. A
// probe is a RunFunction, so sphSolve samples it in-run and sphProbe runs the very same
// object over written times (ProbeRunner): both give the same numbers at the same state.
//
//   NAME { type waveGauge; interval 0.001; plot yes; reference "reference/eta.csv"; ... }
#include "io/CaseDirectory.hpp"
#include "probes/CsvTable.hpp"
#include "probes/GnuplotPlot.hpp"
#include "probes/ProbeOutput.hpp"
#include "solver/RunFunction.hpp"

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

/// Where and for whom a probe writes.
struct ProbeContext {
  std::filesystem::path caseRoot;
  double startTime = 0;            // the output folder postProcessing/<name>/<startTime>
  std::string source = "sphSolve"; // written into each file's header
  std::ostream* log = &std::cout;  // warnings (plots)
  bool staged = false; // files replace their targets only at end() (ProbeOutput, sphProbe)
};

template <int Dim>
class Probe : public RunFunction<Dim> {
public:
  /// Reads the keys every probe has: type, interval, plot, reference.
  Probe(std::string name, const Dictionary& dict, ProbeContext context);

  const std::string& name() const override { return name_; }
  double interval() const override { return interval_; }
  void execute(const RunView<Dim>& view) override { sample(view); }
  /// Commits the files, then plots when `plot yes;` (or setPlot(true)).
  void end() override {
    for (auto& [field, out] : outputs_)
      out->commit();
    if (plot_) plot();
  }

  void setPlot(bool on) { plot_ = on; }
  /// PNG plots of every series (all start-time folders), reference data overlaid.
  virtual void plot() = 0;
  /// Samples once at the state of `view`: one row in each of the probe's files.
  virtual void sample(const RunView<Dim>& view) = 0;

  /// postProcessing/<name>/<startTime>
  std::filesystem::path folder() const;
  /// postProcessing/<name>: where the plots go
  std::filesystem::path plotFolder() const;

protected:
  /// The probe's file of `field`, created with its header at the first call.
  ProbeOutput& output(const std::string& field, const std::string& description,
                      const std::vector<std::string>& probes,
                      const std::vector<std::string>& columns);
  /// <field>.dat of every start-time folder, in time order (a restarted run is one series).
  std::vector<std::filesystem::path> seriesFiles(const std::string& field) const;
  /// A line plot of columns of `field` (column k of the file: 1 = Time), one curve per
  /// column, restarted pieces in the same colour; `reference`, if given, overlaid as points.
  void plotField(const std::string& field, const std::string& png, const std::string& title,
                 const std::string& xlabel, const std::string& ylabel,
                 const std::vector<std::pair<int, std::string>>& columns, const std::string& x,
                 const std::optional<std::filesystem::path>& reference) const;
  /// The `reference` CSV turned into a gnuplot data file in plotFolder(); nothing if unset.
  std::optional<std::filesystem::path>
  referenceData(const std::optional<std::filesystem::path>& csv, const std::string& tag) const;
  /// Reads an optional file key relative to the case root, which must exist.
  std::optional<std::filesystem::path> readReference(const Dictionary& dict,
                                                     const std::string& key) const;
  std::ostream& log() const { return *context_.log; }
  std::string where(const Dictionary& dict, const std::string& key) const;

  std::string name_;
  double interval_ = 0;
  bool plot_ = false;
  std::optional<std::filesystem::path> reference_;
  ProbeContext context_;
  std::map<std::string, std::unique_ptr<ProbeOutput>> outputs_;
};

/// The probe of `dict`'s `type`: waveGauge, slideProfile, points, surfaceFront.
template <int Dim>
std::unique_ptr<Probe<Dim>> createProbe(const std::string& name, const Dictionary& dict,
                                        const ProbeContext& context);

/// The probes as the solver's in-run functions (SolveOptions::functions): controlDict's
/// `functions` made by createProbe, writing into postProcessing/<name>/<startTime>.
RunFunctionFactory probeFunctions();

/// The names probe types go by, for messages and docs.
const std::vector<std::string>& probeTypes();

/// "(1.5 0)"
template <int Dim>
std::string formatPoint(const Vec<Dim>& x);
/// A number as %.10g ("0.2", not "0.200000").
std::string formatNumber(double x);

/// The case's gravity, constant/g under `caseRoot`; (0 -9.81) or (0 0 -9.81) without the file
/// (sphProbe over a case copied without constant/).
template <int Dim>
Vec<Dim> caseGravity(const std::filesystem::path& caseRoot);

/// The step surfaces are scanned in: dp/4 (h/4 when the view has no dp).
template <int Dim>
double scanStep(const RunView<Dim>& v) {
  return 0.25 * (v.dp > 0 ? v.dp : v.h);
}

} // namespace sph
