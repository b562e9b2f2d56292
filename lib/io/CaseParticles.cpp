#include "io/CaseParticles.hpp"

#include "io/SubdomainMerge.hpp"

namespace sph {

namespace fs = std::filesystem;

std::vector<fs::path> CaseParticles::files(const TimeDirectory& t) const {
  if (!decomposed) return {t.path / "particles"};
  std::vector<fs::path> f;
  for (std::size_t k = 0; k < decomposed->processors.size(); ++k)
    f.push_back(decomposed->particles(k, t));
  return f;
}

int CaseParticles::dimension(const TimeDirectory& t) const {
  return readParticleHeader(files(t).front()).dimension;
}

template <int Dim>
ParticleSet<Dim> CaseParticles::read(const TimeDirectory& t, ParticleFileInfo* info) const {
  if (!decomposed) return readParticles<Dim>(t.path / "particles", info);
  MergedParticles<Dim> merged = mergeSubdomains<Dim>(files(t));
  if (info) {
    *info = ParticleFileInfo{};
    info->dimension = Dim;
    info->count = merged.particles.size();
    info->time = merged.time;
    info->step = merged.step;
    info->materials = merged.particles.materialNames;
  }
  return std::move(merged.particles);
}

std::optional<TimeDirectory> CaseParticles::find(double t) const {
  for (const TimeDirectory& time : times)
    if (CaseDirectory::sameTime(time.value, t)) return time;
  return std::nullopt;
}

CaseParticles caseParticles(const CaseDirectory& caseDir, bool decomposedAsked, std::ostream& log) {
  CaseParticles c;
  c.times = caseDir.times();
  bool decomposed = decomposedAsked;
  if (!decomposed && c.times.empty() && !processorDirectories(caseDir).empty()) {
    log << "no time folder at the top of " << caseDir.root().string()
        << ": reading its processor folders" << std::endl;
    decomposed = true;
  }
  if (!decomposed) return c;
  c.decomposed = readableDecomposedCase(caseDir, log);
  c.times = c.decomposed->times;
  return c;
}

template ParticleSet<2> CaseParticles::read<2>(const TimeDirectory&, ParticleFileInfo*) const;
template ParticleSet<3> CaseParticles::read<3>(const TimeDirectory&, ParticleFileInfo*) const;

} // namespace sph
