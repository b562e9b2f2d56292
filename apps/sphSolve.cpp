// sphSolve: runs a case from its start time to endTime, writing time directories.
#include "io/ToolCommandLine.hpp"
#include "probes/Probe.hpp"
#include "solver/Simulation.hpp"
#include "solver/StopRequest.hpp"

#include <iostream>

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  return sph::runTool("sphSolve", [&]() {
    sph::ToolCommandLine cl("sphSolve",
                            "Runs the SPH solver on a case: system/controlDict, constant/, the "
                            "start time's particles.");
    cl.addThreadsOption();
    cl.addOptions()("steps", po::value<long>()->value_name("N"),
                    "stop after N steps (for timing; writes the state reached)");
    cl.addOptions()("force", "run even when the particles seem not to fit in memory");
    if (!cl.parse(argc, argv)) return 0;
    sph::SolveOptions options;
    if (cl.has("steps")) options.maxSteps = cl.get<long>("steps");
    options.force = cl.has("force");
    options.functions = sph::probeFunctions();
    const sph::CaseDirectory caseDir = cl.caseDirectory();
    sph::installStopHandlers();
    sph::runCase(caseDir, std::cout, options);
    return 0;
  });
}
