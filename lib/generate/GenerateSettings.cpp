#include "generate/GenerateSettings.hpp"

#include "io/Dictionary.hpp"
#include "io/PlainName.hpp"

#include <cmath>

namespace sph {

namespace {

std::string tokenText(const Token& t, int indent) {
  switch (t.kind) {
  case Token::Kind::Word:
  case Token::Kind::Number:
    return t.text;
  case Token::Kind::String: {
    std::string s(1, '"');
    s.append(t.text).push_back('"');
    return s;
  }
  case Token::Kind::List: {
    std::string s(1, '(');
    for (std::size_t i = 0; i < t.items.size(); ++i) {
      if (i) s.push_back(' ');
      s.append(tokenText(t.items[i], indent));
    }
    s.push_back(')');
    return s;
  }
  case Token::Kind::Dict: {
    std::string s(1, '\n');
    s.append(std::size_t(indent), ' ').append("{\n").append(dictionaryText(*t.dict, indent + 4));
    s.append(std::size_t(indent), ' ').push_back('}');
    return s;
  }
  }
  return {};
}

} // namespace

std::string dictionaryText(const Dictionary& dict, int indent) {
  std::string s;
  for (const std::string& key : dict.keys()) {
    const auto& tokens = dict.tokens(key);
    s.append(std::size_t(indent), ' ').append(key);
    const bool isDict = tokens.size() == 1 && tokens[0].kind == Token::Kind::Dict;
    for (const Token& t : tokens) {
      if (!isDict) s.push_back(' ');
      s.append(tokenText(t, indent));
    }
    s.append(isDict ? "\n" : ";\n");
  }
  return s;
}

const RegionSpec* GenerateSettings::find(const std::string& group) const {
  for (const RegionSpec& r : regions)
    if (r.group == group) return &r;
  return nullptr;
}

std::size_t GenerateSettings::patchIndex(const std::string& name) const {
  for (std::size_t i = 0; i < patches.size(); ++i)
    if (patches[i].name == name) return i;
  return patches.size();
}

std::string GenerateSettings::where(const RegionSpec& r) const {
  return file + ":" + std::to_string(r.line) + ": regions/" + r.group + ": ";
}

bool GenerateSettings::anySaturated() const {
  for (const RegionSpec& r : regions)
    if (r.saturated == Saturation::Yes) return true;
  return false;
}

GenerateSettings readGenerateSettings(const Dictionary& dict,
                                      const std::filesystem::path& caseRoot) {
  GenerateSettings s;
  s.file = dict.file();
  s.caseRoot = caseRoot;
  const std::string geometry = dict.get<std::string>("geometry");
  s.geometry = std::filesystem::path(geometry).is_absolute() ? std::filesystem::path(geometry)
                                                             : caseRoot / geometry;
  s.dp = dict.getPositive("dp");
  s.dpLine = dict.lineOf("dp");
  s.dimension = dict.get<int>("dimension", 2);
  if (s.dimension != 2 && s.dimension != 3) dict.error("dimension", "must be 2 or 3");
  const std::string lattice = dict.getChoice("lattice", {"square", "hex"}, "square");
  if (lattice == "hex" && s.dimension == 3)
    dict.error("lattice", "the hexagonal lattice is 2D only; use square (cubic in 3D)");
  s.lattice = latticeTypeFromName(lattice);
  if (dict.found("latticeOrigin")) {
    if (s.dimension == 2)
      s.origin.head<2>() = dict.get<Vec<2>>("latticeOrigin");
    else
      s.origin = dict.get<Vec<3>>("latticeOrigin");
  }
  s.meshSizeGiven = dict.found("meshSize");
  s.meshSize = dict.getPositive("meshSize", 2.0 * s.dp);
  s.allowSystemCalls = dict.get<bool>("allowSystemCalls", false);
  if (dict.found("waterLevel")) {
    s.waterLevel = dict.get<double>("waterLevel");
    s.waterLevelLine = dict.lineOf("waterLevel");
  }

  const Dictionary& regions = dict.subDict("regions");
  for (const std::string& group : regions.keys()) {
    RegionSpec r;
    r.group = group;
    r.line = regions.lineOf(group);
    if (!regions.isDict(group)) {
      if (regions.get<std::string>(group) != "ignore")
        regions.error(group, "expected a sub-dictionary { material NAME; } or { wall PATCH; }, "
                             "or the word ignore");
      r.use = RegionUse::Ignore;
      s.regions.push_back(r);
      continue;
    }
    const Dictionary& d = regions.subDict(group);
    const bool material = d.found("material"), wall = d.found("wall");
    if (material == wall)
      d.error(material ? "wall" : "material",
              material ? "give either material or wall, not both"
                       : "give material NAME (constant/materials) or wall PATCH");
    if (material) {
      r.use = RegionUse::Material;
      r.material = d.get<std::string>("material");
      if (s.dimension == 2)
        r.velocity.head<2>() = d.get<Vec<2>>("velocity", Vec<2>::Zero());
      else
        r.velocity = d.get<Vec<3>>("velocity", Vec<3>::Zero());
      if (d.found("saturated")) { // checked against the materials in generateParticles
        r.saturated = d.get<bool>("saturated") ? Saturation::Yes : Saturation::No;
        r.saturatedLine = d.lineOf("saturated");
        if (r.saturated == Saturation::Yes && !s.waterLevel)
          d.error("saturated", "fills the pores below the still water's surface: give "
                               "waterLevel (m, a height along -g) in " +
                                   s.file);
      }
    } else {
      r.use = RegionUse::Wall;
      r.patch = d.get<std::string>("wall");
      requirePlainValue(d, "wall", r.patch, "wall patch");
      if (d.found("layers")) {
        r.layers = d.get<int>("layers");
        if (r.layers < 1) d.error("layers", "must be at least 1");
      }
      WallPatch p;
      p.name = r.patch;
      p.firstGroup = group;
      p.slip = d.getChoice("slip", {"freeSlip", "noSlip"}, "noSlip");
      p.frictionAngle = d.get<double>("frictionAngle", 0.0);
      if (p.frictionAngle < 0 || p.frictionAngle >= 90)
        d.error("frictionAngle", "must lie in [0, 90) degrees");
      if (const Dictionary* m = d.findSubDict("motion")) {
        m->allowKeys(m->keys()); // the solver reads and checks the motion
        m->get<std::string>("type");
        if (m->found("file")) {
          const std::filesystem::path f = caseRoot / m->get<std::string>("file");
          if (!std::filesystem::is_regular_file(f))
            m->error("file", "motion table " + f.string() + " not found");
        }
        p.motion = dictionaryText(*m, 8);
      }
      const std::size_t k = s.patchIndex(p.name);
      if (k == s.patches.size()) {
        s.patches.push_back(p);
      } else {
        const WallPatch& q = s.patches[k];
        if (q.slip != p.slip || q.frictionAngle != p.frictionAngle || q.motion != p.motion)
          d.error("wall", "patch '" + p.name + "' is also given by group " + q.firstGroup +
                              " with other slip, frictionAngle or motion; a patch has one set");
      }
    }
    s.regions.push_back(r);
  }
  if (s.regions.empty()) dict.error("regions", "no region given");
  dict.checkUnknownKeys();
  return s;
}

} // namespace sph
