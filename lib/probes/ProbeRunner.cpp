#include "probes/ProbeRunner.hpp"

#include "io/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "io/PlainName.hpp"
#include "materials/MaterialTable.hpp"
#include "probes/Probe.hpp"
#include "probes/Snapshot.hpp"
#include "solver/CaseSetup.hpp"

#include <cmath>
#include <ostream>

namespace sph {

template <int Dim>
ProbeKernel readProbeKernel(const CaseDirectory& caseDir) {
  return readProbeKernel<Dim>(caseDir, CaseParticles{std::nullopt, caseDir.times()});
}

template <int Dim>
ProbeKernel readProbeKernel(const CaseDirectory& caseDir, const CaseParticles& particles) {
  // The solver's own reading and rule (solver/CaseSetup.hpp), so that in-run and
  // post-processed probes agree.
  const RunControl control =
      RunControl::kernelFromDictionary(Dictionary::fromFile(caseDir.systemFile("controlDict")));
  ProbeKernel k;
  k.kernel = control.kernel;
  k.dp = control.dp;
  if (k.dp <= 0) {
    if (particles.times.empty())
      throw InputError(caseDir.root().string() + ": no time directory with particles");
    const ParticleSet<Dim> p = particles.read<Dim>(particles.times.front());
    k.dp = caseSpacing<Dim>(control, p, MaterialTable::fromFile(caseDir.constantFile("materials")));
    if (k.dp <= 0)
      throw InputError(caseDir.systemFile("controlDict").string() +
                       ": cannot infer dp (no water or soil particle); set dp");
  }
  k.h = control.hFactor * k.dp;
  return k;
}

namespace {

template <int Dim>
void plotInRunFunctions(const CaseDirectory& caseDir, const std::filesystem::path& probeDict,
                        std::ostream& log) {
  const std::filesystem::path controlFile = caseDir.systemFile("controlDict");
  std::error_code ec;
  if (std::filesystem::equivalent(controlFile, probeDict, ec)) return; // sampled and plotted
  const Dictionary control = Dictionary::fromFile(controlFile);
  const Dictionary* functions = control.findSubDict("functions");
  if (!functions) return;
  ProbeContext context;
  context.caseRoot = caseDir.root();
  context.source = "sphSolve";
  context.log = &log;
  for (const std::string& name : functions->keys()) {
    if (!functions->isDict(name)) continue;
    requirePlainKey(*functions, name, "function");
    const auto probe = createProbe<Dim>(name, functions->subDict(name), context);
    if (!std::filesystem::is_directory(probe->plotFolder())) continue; // not run yet
    probe->plot();
    log << "Plotted " << name << " (in-run) in " << probe->plotFolder().string() << std::endl;
  }
}

template <int Dim>
void run(const CaseDirectory& caseDir, const CaseParticles& particles,
         const std::vector<TimeDirectory>& times, const ProbeRunOptions& options,
         std::ostream& log) {
  std::filesystem::path dictFile =
      options.dict.empty() ? caseDir.systemFile("probeDict") : options.dict;
  if (!options.dict.empty() && dictFile.is_relative() && !std::filesystem::exists(dictFile) &&
      std::filesystem::exists(caseDir.root() / dictFile))
    dictFile = caseDir.root() / dictFile;
  const bool haveDict = std::filesystem::exists(dictFile);
  if (!haveDict && !options.snapshot && !(options.plot && options.dict.empty()))
    throw InputError(dictFile.string() +
                     ": no probe dictionary (write system/probeDict or give -dict FILE; -plot "
                     "alone plots the in-run functions of system/controlDict)");
  const Dictionary dict = haveDict ? Dictionary::fromFile(dictFile) : Dictionary();
  const ProbeKernel kernel = readProbeKernel<Dim>(caseDir, particles);

  // -plot also plots the series sphSolve wrote for controlDict's functions.
  if (options.plot && !options.snapshot) plotInRunFunctions<Dim>(caseDir, dictFile, log);

  // The probes.
  std::vector<std::unique_ptr<Probe<Dim>>> probes;
  ProbeContext context;
  context.caseRoot = caseDir.root();
  context.startTime = times.front().value;
  context.source = "sphProbe";
  context.staged = true; // a bad later time must not replace the series already there
  context.log = &log;
  const Dictionary* probesDict = &dict;
  if (const Dictionary* f = dict.findSubDict("functions")) {
    probesDict = f;
    dict.allowKeys(dict.keys());
  }
  std::optional<SnapshotSettings> snapshots;
  if (const Dictionary* s = dict.findSubDict("snapshots"))
    snapshots = SnapshotSettings::fromDictionary(*s, caseDir.root());
  for (const std::string& name : probesDict->keys()) {
    if (probesDict == &dict && (name == "snapshots" || name == "FoamFile")) continue;
    if (!probesDict->isDict(name))
      probesDict->error(name, "expected a probe sub-dictionary { type ...; }");
    if (options.snapshot) {
      probesDict->allowKeys({name});
      continue;
    }
    requirePlainKey(*probesDict, name, "probe");
    probes.push_back(createProbe<Dim>(name, probesDict->subDict(name), context));
    if (options.plot) probes.back()->setPlot(true);
  }
  dict.checkUnknownKeys();
  if (haveDict && probes.empty() && !snapshots && !options.snapshot)
    throw InputError(dictFile.string() + ": no probe defined (expected NAME { type ...; })");

  // Probes over the selected times.
  if (!probes.empty()) {
    for (const TimeDirectory& t : times) {
      ParticleFileInfo info;
      const ParticleSet<Dim> p = particles.read<Dim>(t, &info);
      const RunView<Dim> view{
          p, info.time, info.step, kernel.h, static_cast<int>(kernel.kernel), kernel.dp};
      for (auto& probe : probes)
        probe->execute(view);
      log << "Time " << t.name << ": " << probes.size() << " probe"
          << (probes.size() > 1 ? "s" : "") << " sampled" << std::endl;
    }
    for (auto& probe : probes) {
      probe->end();
      log << "  " << probe->name() << " -> " << probe->folder().string() << std::endl;
    }
  }

  // Snapshots: with -snapshot the selected times (or the dictionary's); otherwise only when
  // the dictionary asks for them.
  if (options.snapshot || snapshots) {
    const SnapshotSettings s = snapshots ? *snapshots : SnapshotSettings{};
    std::vector<TimeDirectory> drawn;
    if (!s.times.empty() && !(options.snapshot && options.timesGiven)) {
      for (double want : s.times) {
        const auto t = particles.find(want);
        if (t)
          drawn.push_back(*t);
        else
          log << "warning: snapshots: no written time " << want << std::endl;
      }
    } else {
      drawn = times;
    }
    const std::filesystem::path folder = caseDir.root() / "postProcessing" / "snapshots";
    for (const TimeDirectory& t : drawn) {
      const ParticleSet<Dim> p = particles.read<Dim>(t);
      const auto png = drawSnapshot<Dim>(p, t.value, kernel.dp, s, folder, log);
      log << "Snapshot " << png.string() << std::endl;
    }
  }
}

} // namespace

void runProbes(const CaseDirectory& caseDir, const CaseParticles& particles,
               const std::vector<TimeDirectory>& times, const ProbeRunOptions& options,
               std::ostream& log) {
  if (times.empty()) throw InputError(caseDir.root().string() + ": no times to probe");
  if (particles.dimension(times.front()) == 3)
    run<3>(caseDir, particles, times, options, log);
  else
    run<2>(caseDir, particles, times, options, log);
}

void runProbes(const CaseDirectory& caseDir, const std::vector<TimeDirectory>& times,
               const ProbeRunOptions& options, std::ostream& log) {
  runProbes(caseDir, CaseParticles{std::nullopt, caseDir.times()}, times, options, log);
}

template ProbeKernel readProbeKernel<2>(const CaseDirectory&);
template ProbeKernel readProbeKernel<3>(const CaseDirectory&);
template ProbeKernel readProbeKernel<2>(const CaseDirectory&, const CaseParticles&);
template ProbeKernel readProbeKernel<3>(const CaseDirectory&, const CaseParticles&);

} // namespace sph
