#pragma once
// The geometry file and every file it includes or merges, recursively, checked before gmsh
// sees any of them: a case from someone else must not run programs or reach files outside its
// folder unless its user says so (share/docs/sphGenerate.md, "Geometry from someone else").
#include "generate/GeoScriptScan.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace sph {

/// Scans `geometry` and, recursively, the files it reads (relative to the reading file's
/// folder). A read outside `caseRoot` (an absolute path, ../, a link leading out) is a
/// finding too. Mesh and CAD data (.stl, .step, .brep, .iges, a .msh that starts with '$')
/// are not scripts and are not scanned; any other file gmsh would run as one. An include loop
/// or a chain deeper than 32 files is an InputError naming file and line.
std::vector<GeoFinding> checkGeometryFiles(const std::filesystem::path& geometry,
                                           const std::filesystem::path& caseRoot);

/// True for a file gmsh reads as mesh or CAD data rather than as a script.
bool isGeometryData(const std::filesystem::path& file);

/// The one-line refusal of `findings` (not empty): the first one with its file, line and
/// command, how many more, and the switch (`allowKey` in `dictFile`, `environmentSwitch`).
std::string geometryRefusal(const std::vector<GeoFinding>& findings, const std::string& dictFile,
                            const std::string& allowKey, const std::string& environmentSwitch);

/// What sphGenerate does before gmsh opens `geometry`: with findings, an InputError
/// (geometryRefusal) unless `allowed`; when allowed, one line per finding on `out`, saying
/// what gmsh will run or read.
void guardGeometry(const std::filesystem::path& geometry, const std::filesystem::path& caseRoot,
                   bool allowed, const std::string& dictFile, std::ostream& out);

/// "geometry/a.geo:3: SystemCall "touch x" (runs a program)", for the list a tool prints
/// when the user allows the commands.
std::string findingLine(const GeoFinding& f);

} // namespace sph
