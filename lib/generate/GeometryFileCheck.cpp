#include "generate/GeometryFileCheck.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <fstream>
#include <ostream>
#include <sstream>

namespace sph {

namespace fs = std::filesystem;

namespace {

constexpr int maxChain = 32;

bool inside(const fs::path& file, const fs::path& root) {
  const fs::path rel = file.lexically_relative(root);
  return !rel.empty() && *rel.begin() != "..";
}

/// The canonical path with links resolved as far as the file exists.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : r;
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Walk {
  fs::path root;
  std::vector<GeoFinding> findings;
  std::vector<fs::path> chain; // the files being read, outermost first
  std::vector<fs::path> done;

  std::string shown(const fs::path& f) const {
    return inside(f, root) ? f.lexically_relative(root).string() : f.string();
  }

  void scan(const fs::path& file) {
    if (std::find(done.begin(), done.end(), file) != done.end()) return;
    done.push_back(file);
    chain.push_back(file);
    const GeoScan s = scanGeoText(readText(file), shown(file));
    findings.insert(findings.end(), s.findings.begin(), s.findings.end());
    for (const GeoFileReference& r : s.references) {
      const fs::path target =
          resolved(fs::path(r.path).is_absolute() ? fs::path(r.path) : file.parent_path() / r.path);
      const std::string where = shown(file) + ":" + std::to_string(r.line) + ": ";
      if (std::find(chain.begin(), chain.end(), target) != chain.end())
        throw InputError(where + r.statement + ": reads " + shown(target) +
                         ", which is already being read (a loop gmsh would follow forever)");
      if (!inside(target, root))
        findings.push_back({shown(file), r.line, r.command, r.statement,
                            "reads a file outside the case (" + target.string() + ")"});
      if (!fs::is_regular_file(target) || isGeometryData(target)) continue;
      if (chain.size() >= maxChain)
        throw InputError(where + r.statement + ": files read within files more than " +
                         std::to_string(maxChain) + " deep");
      scan(target);
    }
    chain.pop_back();
  }
};

} // namespace

bool isGeometryData(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".stl" || ext == ".step" || ext == ".stp" || ext == ".brep" || ext == ".iges" ||
      ext == ".igs")
    return true;
  if (ext != ".msh") return false;
  // gmsh runs a .msh that is not a mesh (no $MeshFormat first) as a script.
  std::ifstream in(file, std::ios::binary);
  char c = 0;
  while (in.get(c) && (c == ' ' || c == '\t' || c == '\r' || c == '\n')) {
  }
  return in && c == '$';
}

std::vector<GeoFinding> checkGeometryFiles(const fs::path& geometry, const fs::path& caseRoot) {
  Walk w;
  w.root = resolved(caseRoot);
  const fs::path top = resolved(geometry);
  if (!fs::is_regular_file(top) || isGeometryData(top)) return {};
  w.scan(top);
  return w.findings;
}

std::string findingLine(const GeoFinding& f) {
  return f.file + ":" + std::to_string(f.line) + ": " + f.statement + " (" + f.effect + ")";
}

std::string geometryRefusal(const std::vector<GeoFinding>& findings, const std::string& dictFile,
                            const std::string& allowKey, const std::string& environmentSwitch) {
  const GeoFinding& f = findings.front();
  std::string s = f.file + ":" + std::to_string(f.line) + ": " + f.command + " " + f.effect + ": " +
                  f.statement;
  if (findings.size() > 1)
    s += " (and " + std::to_string(findings.size() - 1) + " more such command" +
         (findings.size() > 2 ? "s" : "") + ")";
  return s +
         "; gmsh would do this on opening the geometry, so sphGenerate refuses it: if you "
         "trust the file's author, set '" +
         allowKey + " yes;' in " + dictFile + " (or " + environmentSwitch +
         "=1 on your own machine)";
}

void guardGeometry(const fs::path& geometry, const fs::path& caseRoot, bool allowed,
                   const std::string& dictFile, std::ostream& out) {
  const std::vector<GeoFinding> findings = checkGeometryFiles(geometry, caseRoot);
  if (findings.empty()) return;
  if (!allowed)
    throw InputError(
        geometryRefusal(findings, dictFile, "allowSystemCalls", "SPH_ALLOW_SYSTEM_CALLS"));
  out << "allowSystemCalls: gmsh will run these commands of the geometry:\n";
  for (const GeoFinding& f : findings)
    out << "  " << findingLine(f) << "\n";
}

} // namespace sph
