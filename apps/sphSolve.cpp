// sphSolve: runs a case from its start time to endTime, writing time directories; with
// -parallel under mpirun, one subdomain of sphDecompose's per rank (share/docs/parallel.md).
#include "core/Error.hpp"
#include "io/ToolCommandLine.hpp"
#include "parallel/MpiSession.hpp"
#include "parallel/ParallelRun.hpp"
#include "parallel/RankReductions.hpp"
#include "probes/Probe.hpp"
#include "solver/Simulation.hpp"
#include "solver/StopRequest.hpp"

#include <iostream>
#include <string>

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
    cl.addOptions()("parallel", "run decomposed under mpirun, one processor<rank> folder per "
                                "rank (sphDecompose first, sphReconstruct after)");
    if (!cl.parse(argc, argv)) return 0;
    sph::SolveOptions options;
    if (cl.has("steps")) options.maxSteps = cl.get<long>("steps");
    options.force = cl.has("force");
    options.functions = sph::probeFunctions();
    const sph::CaseDirectory caseDir = cl.caseDirectory();
    if (!cl.has("parallel")) {
      // Every rank would run the whole case and write the same time folders.
      if (const int ranks = sph::launcherRanks(); ranks > 1)
        throw sph::InputError("started on " + std::to_string(ranks) +
                              " ranks without -parallel: add -parallel to run the decomposed "
                              "case (sphDecompose), or start sphSolve without mpirun");
      sph::installStopHandlers();
      sph::runCase(caseDir, std::cout, options);
      return 0;
    }
    sph::MpiSession mpi(argc, argv);
    sph::installStopHandlers();
    try {
      sph::runParallelCase(caseDir, std::cout, options);
    } catch (const sph::AgreedError& e) {
      sph::printToolError("sphSolve", e.what());
      sph::waitForRanks(); // the others leave after the message
      return 1;
    } catch (const sph::ReportedOnAnotherRank&) {
      sph::waitForRanks(); // until the reporting rank has printed the message
      return 1;
    }
    return 0;
  });
}
