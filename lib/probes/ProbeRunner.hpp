#pragma once
// sphProbe's work: the probes of system/probeDict (or -dict FILE) over written times, then
// plots and particle snapshots.
//
// probeDict: every sub-dictionary is a probe (as in controlDict's functions), except
// `snapshots { }`. A dictionary with a `functions { }` block takes its probes from there and
// ignores its other keys, so `-dict system/controlDict` reruns a run's in-run probes.
// The kernel and h are the run's (solver/CaseSetup.hpp): `kernel`, `hFactor`, `dp` of
// system/controlDict, dp by default from the particle volumes m / rho_ref of the case's first
// time, as sphSolve takes it.
#include "io/CaseDirectory.hpp"
#include "io/CaseParticles.hpp"
#include "kernels/Kernel.hpp"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <vector>

namespace sph {

struct ProbeRunOptions {
  std::filesystem::path dict; // empty: system/probeDict
  bool plot = false;          // -plot: plot every probe
  bool snapshot = false;      // -snapshot: draw snapshots only (no probes)
  bool timesGiven = false;    // -time / -latestTime given: they pick the snapshot times too
};

/// The interpolation settings of a case's run.
struct ProbeKernel {
  KernelType kernel = KernelType::CubicSpline;
  double dp = 0, h = 0;
};
template <int Dim>
ProbeKernel readProbeKernel(const CaseDirectory& caseDir);
/// The same, dp from `particles`' first time (a decomposed case's processor folders).
template <int Dim>
ProbeKernel readProbeKernel(const CaseDirectory& caseDir, const CaseParticles& particles);

/// Runs the probes on `times` (sorted, from particles.times). Throws InputError for a bad
/// dictionary.
void runProbes(const CaseDirectory& caseDir, const CaseParticles& particles,
               const std::vector<TimeDirectory>& times, const ProbeRunOptions& options,
               std::ostream& log);
/// The same on the case's own time folders.
void runProbes(const CaseDirectory& caseDir, const std::vector<TimeDirectory>& times,
               const ProbeRunOptions& options, std::ostream& log);

} // namespace sph
