// sphProbe: wave gauges, slide profiles, point probes and surface fronts over written times
// (system/probeDict), their plots, and particle snapshots. Keys: share/docs/sphProbe.md.
#include "io/ToolCommandLine.hpp"
#include "probes/ProbeRunner.hpp"

#include <iostream>

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  return sph::runTool("sphProbe", [&]() {
    sph::ToolCommandLine cl("sphProbe",
                            "Samples the probes of system/probeDict on written times into "
                            "postProcessing/<name>/<time>/, plots them, draws snapshots.");
    cl.addOptions()("dict", po::value<std::string>()->value_name("FILE"),
                    "probe dictionary (default system/probeDict; relative to the case or the "
                    "current folder)")("plot", "PNG plots of every probe series (gnuplot)")(
        "snapshot",
        "only draw particle snapshots (probeDict snapshots { }, or the selected times)")(
        "decomposed", "read the processor folders of a parallel run, each time's subdomains "
                      "merged (the default when the case has no time folder of its own)");
    cl.addTimeOptions();
    if (!cl.parse(argc, argv)) return 0;
    sph::ProbeRunOptions options;
    if (cl.has("dict")) options.dict = cl.get<std::string>("dict");
    options.plot = cl.has("plot");
    options.snapshot = cl.has("snapshot");
    options.timesGiven = cl.has("time") || cl.has("latestTime");
    const sph::CaseDirectory caseDir = cl.caseDirectory();
    const sph::CaseParticles particles =
        sph::caseParticles(caseDir, cl.has("decomposed"), std::cout);
    sph::runProbes(caseDir, particles,
                   particles.decomposed ? cl.selectFrom(particles.times) : cl.selectedTimes(),
                   options, std::cout);
    return 0;
  });
}
