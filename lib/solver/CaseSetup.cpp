#include "solver/CaseSetup.hpp"

#include "core/FormatVec.hpp"
#include "core/ParticleSpacing.hpp"
#include "io/ParticleFile.hpp"
#include "io/PlainName.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

namespace sph {

template <int Dim>
CaseSetup<Dim> readCaseSettings(const CaseDirectory& caseDir) {
  CaseSetup<Dim> s;
  s.caseDir = caseDir;
  s.controlFile = caseDir.systemFile("controlDict").string();
  const Dictionary controlDict = Dictionary::fromFile(caseDir.systemFile("controlDict"));
  s.control = RunControl::fromDictionary(controlDict);
  if (const Dictionary* fd = controlDict.findSubDict("functions")) {
    s.functions = *fd; // its keys are checked where the run makes the functions
    fd->allowKeys(fd->keys());
  }
  controlDict.checkUnknownKeys();
  if (s.control.dimension != 0 && s.control.dimension != Dim)
    controlDict.error("dimension", "is " + std::to_string(s.control.dimension) +
                                       " but the particle file is " + std::to_string(Dim) + "D");

  const Dictionary gDict = Dictionary::fromFile(caseDir.constantFile("g"));
  s.g = gDict.get<Vec<Dim>>("g");
  gDict.checkUnknownKeys();

  const Dictionary materialsDict = Dictionary::fromFile(caseDir.constantFile("materials"));
  s.materials = MaterialTable::fromDictionary(materialsDict);
  materialsDict.checkUnknownKeys();

  if (std::filesystem::exists(caseDir.constantFile("wallPatches"))) {
    const Dictionary wp = Dictionary::fromFile(caseDir.constantFile("wallPatches"));
    for (const std::string& name : wp.keys()) {
      if (!wp.isDict(name)) wp.error(name, "expected a wall patch sub-dictionary");
      requirePlainKey(wp, name, "wall patch");
      const Dictionary& pd = wp.subDict(name);
      pd.allowKeys({"layers", "group", "thickness"}); // sphGenerate's own record
      s.patches.push_back(WallPatch<Dim>::fromDictionary(name, pd, caseDir.root()));
    }
    wp.checkUnknownKeys();
  }
  return s;
}

template <int Dim>
CaseSetup<Dim> readCase(const CaseDirectory& caseDir) {
  CaseSetup<Dim> s = readCaseSettings<Dim>(caseDir);
  const TimeDirectory start = startTimeDirectory(caseDir, s.control);
  ParticleFileInfo info;
  s.particles = readParticles<Dim>(start.path / "particles", &info);
  s.time = info.time;
  s.step = info.step;
  if (s.particles.owned == 0)
    throw InputError((start.path / "particles").string() + ": no particles");
  resolveCase(s);
  return s;
}

template <int Dim>
void resolveCase(CaseSetup<Dim>& s) {
  const MaterialTable& materials = s.materials;
  ParticleSet<Dim>& p = s.particles;
  s.maxNu = 0.0;
  s.leastPorosity = 1.0;
  s.hasSoil = false;
  PhaseTable fromMaterials;
  for (std::uint16_t id = 0; id < materials.size(); ++id) {
    const PhaseConstants c = phaseOfMaterial(materials, id);
    s.maxNu = std::max(s.maxNu, c.nu);
    if (c.porous) s.leastPorosity = std::min(s.leastPorosity, c.porosity);
    s.hasSoil = s.hasSoil || c.role == Role::Soil;
    fromMaterials.push_back(c);
  }

  const std::string prefix = WallPatch<Dim>::materialPrefix;
  s.phases.clear();
  s.movingWalls = s.soilAndWater = s.bedFriction = false;
  for (const std::string& name : p.materialNames) {
    if (name.rfind(prefix, 0) == 0) {
      const std::string patch = name.substr(prefix.size());
      int k = -1;
      for (std::size_t q = 0; q < s.patches.size(); ++q)
        if (s.patches[q].name == patch) k = static_cast<int>(q);
      if (k < 0) { // a patch sphGenerate did not record: a fixed free-slip wall
        WallPatch<Dim> wp;
        wp.name = patch;
        s.patches.push_back(wp);
        k = static_cast<int>(s.patches.size() - 1);
      }
      const WallPatch<Dim>& wp = s.patches[static_cast<std::size_t>(k)];
      PhaseConstants c = wallPhase(materials, k);
      c.noSlip = wp.slip == Slip::NoSlip;
      c.bedFrictionTan = wp.frictionTan();
      s.movingWalls = s.movingWalls || wp.motion.has_value();
      s.bedFriction = s.bedFriction || c.bedFrictionTan > 0.0;
      s.phases.push_back(c);
    } else {
      s.phases.push_back(fromMaterials.at(materials.index(name)));
    }
    s.soilAndWater = s.soilAndWater || s.phases.back().role == Role::Water;
  }
  s.soilAndWater = s.soilAndWater && s.hasSoil;
  s.porous = s.soilAndWater && std::any_of(s.phases.begin(), s.phases.end(),
                                           [](const PhaseConstants& c) { return c.porous; });
  // Every particle's role must agree with its material.
  for (std::size_t i = 0; i < p.owned; ++i) {
    if (p.material[i] >= s.phases.size())
      throw InputError("particle id " + std::to_string(p.id[i]) + ": material id " +
                       std::to_string(p.material[i]) + " has no name in the particle file");
    if (s.phases[p.material[i]].role != p.role[i])
      throw InputError("particle id " + std::to_string(p.id[i]) + ": role " + roleName(p.role[i]) +
                       " does not match its material '" + p.materialNames[p.material[i]] + "'");
  }

  s.dp = caseSpacing<Dim>(s.control, p, materials);
  if (s.dp <= 0)
    throw InputError("cannot infer dp: no water or soil particle; set dp in controlDict");
  s.h = s.control.hFactor * s.dp;

  using VecD = Vec<Dim>;
  VecD lo, hi;
  if (s.control.domainMin) {
    if (s.control.domainMin->size() != Dim)
      throw InputError(s.controlFile + ": domain min/max must have " + std::to_string(Dim) +
                       " components");
    for (int d = 0; d < Dim; ++d) {
      lo[d] = (*s.control.domainMin)[static_cast<std::size_t>(d)];
      hi[d] = (*s.control.domainMax)[static_cast<std::size_t>(d)];
    }
  } else { // the particles' bounding box, grown by half its size and four supports
    lo = p.position[0];
    hi = lo;
    for (std::size_t i = 0; i < p.owned; ++i) {
      lo = lo.cwiseMin(p.position[i]);
      hi = hi.cwiseMax(p.position[i]);
    }
    growDomain<Dim>(lo, hi, s.h);
  }
  s.domainLo = lo;
  s.domainHi = hi;
  for (std::size_t i = 0; i < p.owned; ++i) {
    bool inside = true;
    for (int d = 0; d < Dim; ++d)
      inside = inside && p.position[i][d] >= lo[d] && p.position[i][d] <= hi[d]; // false for NaN
    if (!inside)
      throw InputError("particle id " + std::to_string(p.id[i]) + " at " +
                       formatVec<Dim>(p.position[i]) + " lies outside the domain " +
                       formatVec<Dim>(lo) + " - " + formatVec<Dim>(hi) +
                       " (system/controlDict domain { min; max; })");
  }
}

template <int Dim>
void growDomain(Vec<Dim>& lo, Vec<Dim>& hi, double h) {
  const Vec<Dim> margin = (0.5 * (hi - lo)).array() + 8.0 * h;
  lo -= margin;
  hi += margin;
}

template <int Dim>
void setStrengthReduction(CaseSetup<Dim>& setup, double srf) {
  MaterialTable reduced;
  for (Material m : setup.materials.all()) {
    if (auto* soil = std::get_if<SoilModel>(&m.model))
      std::visit([&](auto& model) { model.SRF = srf; }, *soil);
    reduced.add(std::move(m));
  }
  reduced.setInteractions(setup.materials.interactions());
  setup.materials = std::move(reduced);
  resolveCase(setup);
}

template <int Dim>
double caseSpacing(const RunControl& control, const ParticleSet<Dim>& p,
                   const MaterialTable& materials) {
  if (control.dp > 0) return control.dp;
  return particleSpacing<Dim>(p, [&](std::uint16_t m) {
    return materials[materials.index(p.materialNames[m])].referenceDensity();
  });
}

TimeDirectory startTimeDirectory(const CaseDirectory& caseDir, const RunControl& control) {
  const std::string dict = caseDir.systemFile("controlDict").string();
  if (control.startFrom == "latestTime") {
    if (const auto t = caseDir.latestTime()) return *t;
    throw InputError(dict +
                     ": startFrom latestTime, but the case has no time directory with particles");
  }
  if (const auto t = caseDir.findTime(control.startTime)) return *t;
  const std::string name = CaseDirectory::timeName(control.startTime);
  throw InputError(dict + ": startTime " + name + " has no directory " +
                   (caseDir.root() / name).string() +
                   " with a particles file (run sphGenerate first)");
}

int caseDimension(const CaseDirectory& caseDir) {
  const RunControl control =
      RunControl::fromDictionary(Dictionary::fromFile(caseDir.systemFile("controlDict")));
  return readParticleHeader(startTimeDirectory(caseDir, control).path / "particles").dimension;
}

template CaseSetup<2> readCaseSettings<2>(const CaseDirectory&);
template CaseSetup<3> readCaseSettings<3>(const CaseDirectory&);
template void growDomain<2>(Vec<2>&, Vec<2>&, double);
template void growDomain<3>(Vec<3>&, Vec<3>&, double);
template CaseSetup<2> readCase<2>(const CaseDirectory&);
template CaseSetup<3> readCase<3>(const CaseDirectory&);
template void resolveCase<2>(CaseSetup<2>&);
template void resolveCase<3>(CaseSetup<3>&);
template void setStrengthReduction<2>(CaseSetup<2>&, double);
template void setStrengthReduction<3>(CaseSetup<3>&, double);
template double caseSpacing<2>(const RunControl&, const ParticleSet<2>&, const MaterialTable&);
template double caseSpacing<3>(const RunControl&, const ParticleSet<3>&, const MaterialTable&);

} // namespace sph
