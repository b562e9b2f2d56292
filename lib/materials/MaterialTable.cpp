#include "materials/MaterialTable.hpp"

#include "io/Dictionary.hpp"
#include "io/PlainName.hpp"

#include <functional>
#include <map>

namespace sph {

double Material::referenceDensity() const {
  return std::visit(
      [](const auto& m) {
        if constexpr (std::is_same_v<std::decay_t<decltype(m)>, Water>)
          return m.eos.rho0;
        else
          return m.rho;
      },
      model);
}

double Material::soundSpeed() const {
  return std::visit(
      [](const auto& m) {
        if constexpr (std::is_same_v<std::decay_t<decltype(m)>, Water>)
          return m.eos.c0;
        else
          return m.soundSpeed();
      },
      model);
}

Water Water::fromDictionary(const Dictionary& d) {
  Water w;
  w.eos.rho0 = d.getPositive("rho0", 1000.0);
  w.eos.c0 = d.getPositive("c0");
  w.eos.gamma = d.getPositive("gamma", 7.0);
  if (const Dictionary* v = d.findSubDict("viscosity")) {
    w.alpha = v->get<double>("alpha", w.alpha);
    w.beta = v->get<double>("beta", w.beta);
    w.nu = v->get<double>("nu", w.nu);
    if (w.alpha < 0 || w.beta < 0 || w.nu < 0)
      v->error("alpha", "viscosity coefficients must not be negative");
  }
  if (const Dictionary* dd = d.findSubDict("densityDiffusion")) {
    w.delta = dd->get<double>("delta", w.delta);
    if (w.delta < 0) dd->error("delta", "must not be negative");
  }
  return w;
}

DruckerPragerBui2008 DruckerPragerBui2008::fromDictionary(const Dictionary& d) {
  DruckerPragerBui2008 s;
  s.rho = d.getPositive("rho");
  s.E = d.getPositive("E");
  s.nu = d.get<double>("nu");
  if (s.nu <= -1.0 || s.nu >= 0.5) d.error("nu", "Poisson's ratio must lie in (-1, 0.5)");
  s.c = d.get<double>("c", 0.0);
  if (s.c < 0) d.error("c", "cohesion must not be negative");
  s.phi = d.get<double>("phi");
  if (s.phi < 0 || s.phi >= 90) d.error("phi", "friction angle must lie in [0, 90) degrees");
  s.psi = d.get<double>("psi", 0.0);
  if (s.psi < 0 || s.psi > s.phi) d.error("psi", "dilatancy angle must lie in [0, phi]");
  s.SRF = d.getPositive("SRF", 1.0);
  s.K0 = d.get<double>("K0", -1.0);
  const std::string cone =
      d.getChoice("coneMatch", {"planeStrain", "inner", "outer"}, "planeStrain");
  s.coneMatch = cone == "inner"   ? ConeMatch::Inner
                : cone == "outer" ? ConeMatch::Outer
                                  : ConeMatch::PlaneStrain;
  const std::vector<double> range =
      d.get<std::vector<double>>("densityRange", {s.densityMin, s.densityMax});
  if (range.size() != 2 || !(range[0] > 0.0) || !(range[0] <= 1.0) || !(range[1] >= 1.0))
    d.error("densityRange", "expected (min max) relative to rho, 0 < min <= 1 <= max");
  s.densityMin = range[0];
  s.densityMax = range[1];
  if (const Dictionary* a = d.findSubDict("artificialStress")) {
    s.artificialStressEpsilon = a->get<double>("epsilon", s.artificialStressEpsilon);
    s.artificialStressN = a->get<double>("n", s.artificialStressN);
  }
  if (const Dictionary* v = d.findSubDict("viscosity")) {
    s.alpha = v->get<double>("alpha", s.alpha);
    s.beta = v->get<double>("beta", s.beta);
  }
  return s;
}

namespace {

using Factory = std::function<decltype(Material::model)(const Dictionary&)>;

const std::map<std::string, Factory>& factories() {
  static const std::map<std::string, Factory> f{
      {"water", [](const Dictionary& d) { return Water::fromDictionary(d); }},
      {"druckerPrager",
       [](const Dictionary& d) { return DruckerPragerBui2008::fromDictionary(d); }},
  };
  return f;
}

} // namespace

MaterialTable MaterialTable::fromDictionary(const Dictionary& dict) {
  MaterialTable table;
  std::vector<std::string> types;
  for (const auto& [name, f] : factories())
    types.push_back(name);
  for (const std::string& key : dict.keys()) {
    if (key == "interactions") continue;
    if (!dict.isDict(key)) dict.error(key, "expected a material sub-dictionary { type ...; }");
    requirePlainKey(dict, key, "material");
    const Dictionary& m = dict.subDict(key);
    const std::string type = m.getChoice("type", types);
    table.materials_.push_back(Material{key, factories().at(type)(m)});
  }
  if (table.materials_.empty())
    throw InputError(dict.file() +
                     ": no material defined (expected e.g. water { type water; ... })");
  if (table.materials_.size() > 65535) throw InputError(dict.file() + ": too many materials");
  if (dict.found("interactions")) table.readInteractions(dict);
  return table;
}

void MaterialTable::readInteractions(const Dictionary& dict) {
  if (!dict.isDict("interactions"))
    dict.error("interactions",
               "expected a sub-dictionary { water-soil { type virtualProperties | porous; } }");
  const Dictionary& in = dict.subDict("interactions");
  for (const std::string& pair : in.keys()) {
    if (!in.isDict(pair)) in.error(pair, "expected { type virtualProperties | porous; }");
    const std::size_t dash = pair.find('-');
    if (dash == std::string::npos)
      in.error(pair, "expected the two materials' names joined by '-', e.g. water-soil");
    const auto material = [&](const std::string& name) -> std::uint16_t {
      try {
        return index(name);
      } catch (const InputError& e) {
        in.error(pair, e.what());
      }
    };
    std::uint16_t a = material(pair.substr(0, dash)), b = material(pair.substr(dash + 1));
    if (materials_[a].role() == materials_[b].role())
      in.error(pair, "an interaction joins a water and a soil material");
    if (materials_[a].role() == Role::Soil) std::swap(a, b);
    const Dictionary& d = in.subDict(pair);
    // The reference paper's coupling (section 2.3) is the default: every soil and water
    // interact by it whether named here or not.
    SoilWaterInteraction coupling;
    coupling.water = a;
    coupling.soil = b;
    if (d.getChoice("type", {"virtualProperties", "porous"}) == "porous") {
      coupling.coupling = Coupling::Porous;
      DragErgun1952& drag = coupling.drag;
      drag.porosity = d.get<double>("porosity");
      if (!(drag.porosity > 0.0 && drag.porosity < 1.0))
        d.error("porosity", "the pore volume fraction must lie in (0, 1)");
      drag.grainDiameter = d.getPositive("grainDiameter");
      drag.dynamicViscosity = d.getPositive("dynamicViscosity", drag.dynamicViscosity);
      const std::vector<double> ergun =
          d.get<std::vector<double>>("ergun", {drag.viscousCoefficient, drag.inertialCoefficient});
      if (ergun.size() != 2 || !(ergun[0] > 0.0) || !(ergun[1] >= 0.0))
        d.error("ergun", "expected (a b), a > 0 and b >= 0 (Ergun's 150 1.75)");
      drag.viscousCoefficient = ergun[0];
      drag.inertialCoefficient = ergun[1];
    } else {
      coupling.stress = d.getChoice("stress", {"effective", "total"}, "effective") == "total"
                            ? PoreStress::Total
                            : PoreStress::Effective;
    }
    // The water at a soil particle is interpolated over every water: one choice per soil.
    for (const SoilWaterInteraction& other : interactions_)
      if (other.soil == b &&
          (other.stress != coupling.stress || other.coupling != coupling.coupling))
        d.error("type", "soil '" + materials_[b].name +
                            "' is named by another interaction with another coupling");
    d.checkUnknownKeys();
    interactions_.push_back(coupling);
  }
  in.checkUnknownKeys();
}

SoilWaterInteraction MaterialTable::interactionOf(std::uint16_t soil) const {
  for (const SoilWaterInteraction& c : interactions_)
    if (c.soil == soil) return c;
  SoilWaterInteraction defaults;
  defaults.soil = soil;
  return defaults;
}

MaterialTable MaterialTable::fromFile(const std::filesystem::path& file) {
  return fromDictionary(Dictionary::fromFile(file));
}

std::uint16_t MaterialTable::index(const std::string& name) const {
  for (std::size_t i = 0; i < materials_.size(); ++i)
    if (materials_[i].name == name) return static_cast<std::uint16_t>(i);
  const std::string near = nearest(name, names());
  throw InputError("unknown material '" + name + "'" +
                   (near.empty() ? "" : "; did you mean '" + near + "'?"));
}

std::vector<std::string> MaterialTable::names() const {
  std::vector<std::string> n;
  for (const Material& m : materials_)
    n.push_back(m.name);
  return n;
}

} // namespace sph
