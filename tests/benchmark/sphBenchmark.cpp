// sphBenchmark: times the solver on a case without writing anything, and prints what the
// performance issue compares: particles, steps, wall time, particle-steps/s, interactions/s,
// neighbours per particle, the share of each phase and the peak memory.
//
//   sphBenchmark -case cases/damBreak2D [-steps N | -endTime T] [-threads N]
#include "io/ParticleFile.hpp"
#include "io/ToolCommandLine.hpp"
#include "physics/PairsFourWideChoice.hpp"
#include "probes/Probe.hpp"
#include "solver/Simulation.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace {

template <int Dim>
void bench(const sph::CaseDirectory& c, const sph::SolveOptions& o, double endTime) {
  std::ostringstream quiet;
  sph::CaseSetup<Dim> setup = sph::readCase<Dim>(c);
  if (endTime >= 0) setup.control.endTime = endTime;
  sph::Simulation<Dim> sim(std::move(setup), quiet, o);
  const double start = sim.time();
  const double t0 = omp_get_wtime();
  sim.run();
  const double wall = omp_get_wtime() - t0;
  if (sim.stepsDone() == 0) { // a case already at its endTime (startFrom latestTime)
    std::ostringstream m;
    m << c.root().string() << ": nothing to time: the run starts at t = " << start
      << " s, its endTime (system/controlDict, startFrom latestTime); remove the time "
         "directories after 0 or give -endTime";
    throw sph::InputError(m.str());
  }
  const auto& pt = sim.phaseTimes();
  const double n = static_cast<double>(sim.particles().owned);
  const double steps = static_cast<double>(sim.stepsDone());
  const int evals = sim.control().integrator == sph::IntegratorType::Symplectic ? 2 : 1;
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  const double rssMB = static_cast<double>(ru.ru_maxrss) / 1024.0;
  const double total = pt.total() > 0 ? pt.total() : 1.0;
  std::printf("case          %s (%dD)\n", c.name().c_str(), Dim);
  std::printf("threads       %d\n", omp_get_max_threads());
  std::printf("pairs         %s\n", sph::pairsFourWideChosen()
                                        ? "four at a time (AVX2)"
                                        : "two at a time (SSE2; SPH_SIMD, share/docs/sphSolve.md)");
  std::printf("particles     %.0f\n", n);
  std::printf("steps         %.0f (simulated %.6g s from t = %.6g s, %d rate evaluations per "
              "step)\n",
              steps, sim.time() - start, start, evals);
  std::printf("wall time     %.3f s (%.3f ms/step)\n", wall, 1e3 * wall / steps);
  std::printf("particle-steps/s   %.4g\n", n * steps / wall);
  std::printf("interactions/s     %.4g\n", static_cast<double>(sim.interactions()) / wall);
  std::printf("neighbours/particle %.1f\n",
              static_cast<double>(sim.interactions()) / (n * steps * evals));
  std::printf("phases        neighbour search %.1f %% (reordering %.1f %%), walls %.1f %%, "
              "density/force %.1f %%, integration %.1f %%, output %.1f %%, functions %.1f %%\n",
              100 * pt.neighbours / total, 100 * pt.reorder / total, 100 * pt.walls / total,
              100 * pt.rates / total, 100 * pt.integration / total, 100 * pt.output / total,
              100 * pt.functions / total);
  std::printf("peak memory   %.1f MB (%.0f bytes/particle)\n", rssMB, rssMB * 1048576.0 / n);
}

} // namespace

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  return sph::runTool("sphBenchmark", [&]() {
    sph::ToolCommandLine cl("sphBenchmark", "Times the solver on a case; writes nothing.");
    cl.addOptions()("steps", po::value<long>()->value_name("N"), "steps to run (default 200)")(
        "endTime", po::value<double>()->value_name("T"),
        "run to simulated time T instead (s, as controlDict's endTime)");
    cl.addThreadsOption();
    if (!cl.parse(argc, argv)) return 0;
    sph::SolveOptions o;
    if (cl.has("steps") && cl.has("endTime"))
      throw sph::InputError("give -steps or -endTime, not both");
    o.maxSteps = cl.has("endTime") ? -1 : cl.has("steps") ? cl.get<long>("steps") : 200;
    const double endTime = cl.has("endTime") ? cl.get<double>("endTime") : -1.0;
    o.writeResults = false;
    o.progress = false;
    o.functions = sph::probeFunctions(); // made as sphSolve makes them, never sampled
    const sph::CaseDirectory c = cl.caseDirectory();
    const int dim = sph::caseDimension(c);
    if (dim == 3)
      bench<3>(c, o, endTime);
    else
      bench<2>(c, o, endTime);
    return 0;
  });
}
