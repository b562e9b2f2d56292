// The probes by `type` name, for sphSolve's controlDict functions and for sphProbe.
#include "io/Dictionary.hpp"
#include "probes/EnergyBudget.hpp"
#include "probes/Interpenetration.hpp"
#include "probes/PointProbe.hpp"
#include "probes/SlideProfile.hpp"
#include "probes/SurfaceFront.hpp"
#include "probes/WaveGauge.hpp"

namespace sph {

template <int Dim>
std::unique_ptr<Probe<Dim>> createProbe(const std::string& name, const Dictionary& dict,
                                        const ProbeContext& context) {
  const std::string type = dict.getChoice("type", probeTypes());
  if (type == "waveGauge") return std::make_unique<WaveGauge<Dim>>(name, dict, context);
  if (type == "slideProfile") return std::make_unique<SlideProfile<Dim>>(name, dict, context);
  if (type == "points") return std::make_unique<PointProbe<Dim>>(name, dict, context);
  if (type == "energy") return std::make_unique<EnergyBudget<Dim>>(name, dict, context);
  if (type == "interpenetration")
    return std::make_unique<Interpenetration<Dim>>(name, dict, context);
  return std::make_unique<SurfaceFront<Dim>>(name, dict, context);
}

template std::unique_ptr<Probe<2>> createProbe<2>(const std::string&, const Dictionary&,
                                                  const ProbeContext&);
template std::unique_ptr<Probe<3>> createProbe<3>(const std::string&, const Dictionary&,
                                                  const ProbeContext&);

namespace {

/// controlDict's function `name` as a probe, written by sphSolve into
/// postProcessing/<name>/<startTime>.
template <int Dim>
std::unique_ptr<RunFunction<Dim>> makeProbeFunction(const std::string& name, const Dictionary& dict,
                                                    const CaseDirectory& caseDir,
                                                    double startTime) {
  ProbeContext context;
  context.caseRoot = caseDir.root();
  context.startTime = startTime;
  context.source = "sphSolve";
  return createProbe<Dim>(name, dict, context);
}

} // namespace

RunFunctionFactory probeFunctions() {
  return {makeProbeFunction<2>, makeProbeFunction<3>};
}

} // namespace sph
