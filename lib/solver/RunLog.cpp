#include "solver/RunLog.hpp"

#include "solver/PhaseTimes.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace sph {

namespace {

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

} // namespace

template <int Dim>
void RunLog::banner(const CaseSetup<Dim>& setup, const ParticleSet<Dim>& p,
                    const std::vector<std::string>& functions, bool toolDamping) const {
  const RunControl& control = setup.control;
  const MaterialTable& materials = setup.materials;
  std::size_t count[3] = {0, 0, 0};
  for (std::size_t i = 0; i < p.owned; ++i)
    ++count[static_cast<int>(p.role[i])];
  const char* kernel = control.kernel == KernelType::WendlandC2 ? "wendlandC2" : "cubicSpline";
  out_ << "sphSolve  case " << (setup.caseDir ? setup.caseDir->root().string() : "(in memory)")
       << "\n"
       << "  dimension " << Dim << "D, particles " << p.owned << " (water " << count[0] << ", soil "
       << count[1] << ", wall " << count[2] << ")\n"
       << "  kernel " << kernel << ", dp " << setup.dp << " m, h " << setup.h << " m (hFactor "
       << control.hFactor << ")\n"
       << "  integrator "
       << (control.integrator == IntegratorType::Symplectic ? "symplectic" : "leapfrog") << ", CFL "
       << control.CFL << ", maxDeltaT " << control.maxDeltaT << " s"
       << (control.soilSubCycling && setup.soilAndWater ? ", the soil sub-cycled" : "") << "\n"
       << "  time " << setup.time << " -> " << control.endTime << " s, write every "
       << control.writeInterval << " s, threads " << omp_get_max_threads() << "\n";
  if (control.soilDamping > 0.0 && !toolDamping)
    out_ << "  soil damping " << control.soilDamping
         << " 1/s until t = " << control.soilDampingUntil << " s (dynamic relaxation)\n";
  for (const Material& m : materials.all()) {
    out_ << "  material " << m.name << ": ";
    m.describe(out_);
    if (m.role() == Role::Soil) {
      const SoilWaterInteraction c = materials.interactionOf(materials.index(m.name));
      if (c.coupling == Coupling::Porous)
        out_ << "    porous (with " << materials[c.water].name << "): porosity " << c.drag.porosity
             << ", grain diameter " << c.drag.grainDiameter << " m, permeability "
             << c.drag.permeability() << " m^2, Ergun (" << c.drag.viscousCoefficient << " "
             << c.drag.inertialCoefficient << "), mu " << c.drag.dynamicViscosity << " Pa s\n";
    }
  }
  for (const WallPatch<Dim>& wp : setup.patches)
    out_ << "  wall patch " << wp.name << ": " << (wp.slip == Slip::NoSlip ? "noSlip" : "freeSlip")
         << (wp.motion ? ", prescribed motion" : "") << "\n";
  for (const std::string& f : functions)
    out_ << "  function " << f << "\n";
  out_ << std::flush;
}

void RunLog::start(double time) {
  wallStart_ = wallClock();
  lastLine_ = wallStart_;
  startTime_ = time;
}

void RunLog::progress(const RunProgress& at, bool force) {
  const double wall = wallClock();
  if (!force && wall - lastLine_ < logInterval_) return;
  lastLine_ = wall;
  const double elapsed = wall - wallStart_;
  const double simRate = (at.time - startTime_) / std::max(elapsed, 1e-9);
  const double eta = simRate > 0 ? (at.endTime - at.time) / simRate : -1;
  char soil[32] = "";
  if (at.soilSubSteps > 1) std::snprintf(soil, sizeof soil, ", soil in %d", at.soilSubSteps);
  char line[256];
  std::snprintf(line, sizeof line,
                "t = %-10.6g step %-8ld dt %.3e (%s%s)  N %zu  |v|max %.4g m/s  %.3g ms/step  "
                "ETA %s",
                at.time, at.step, at.allowedDt, stepLimitName(at.limit), soil, at.particles,
                at.maxSpeed, 1e3 * elapsed / std::max<long>(at.stepsDone, 1),
                formatDuration(eta).c_str());
  out_ << line << std::endl;
}

void RunLog::stopped(int signal, double time, long step) const {
  out_ << "Stopped by signal " << signal << " at t = " << time << " s (step " << step
       << "); the state is written. Resume with startFrom latestTime." << std::endl;
}

void RunLog::gathered(const GatheredCounts& c) const {
  if (c.samples == 0) return;
  const double mean = static_cast<double>(c.sum) / static_cast<double>(c.samples);
  const double of = static_cast<double>(std::max<std::size_t>(c.caseParticles, 1));
  std::ostringstream line; // its own format flags, not the log's
  line << std::fixed << "Functions: " << c.samples << " samples on rank 0, particles gathered a "
       << "sample " << std::setprecision(0) << mean << " mean, " << c.most
       << " at most, of the case's " << c.caseParticles << " (" << std::setprecision(1)
       << 100.0 * mean / of << " %, at most " << 100.0 * static_cast<double>(c.most) / of << " %)";
  if (c.nearbySum > 0)
    line << "; copies received by the ranks for kernel sums at their own particles "
         << std::setprecision(0)
         << static_cast<double>(c.nearbySum) / static_cast<double>(c.samples)
         << " a sample, at most " << c.nearbyMost;
  out_ << line.str() << std::endl;
}

void RunLog::end(double time, long stepsDone, std::size_t particles) const {
  const double elapsed = wallClock() - wallStart_;
  const double ps = static_cast<double>(particles) * static_cast<double>(stepsDone);
  out_ << "End: t = " << time << " s, " << stepsDone << " steps in " << std::setprecision(4)
       << elapsed << " s wall, " << ps / std::max(elapsed, 1e-9) << " particle-steps/s"
       << std::endl;
}

template void RunLog::banner<2>(const CaseSetup<2>&, const ParticleSet<2>&,
                                const std::vector<std::string>&, bool) const;
template void RunLog::banner<3>(const CaseSetup<3>&, const ParticleSet<3>&,
                                const std::vector<std::string>&, bool) const;

} // namespace sph
