#pragma once
// What a gmsh geometry text does beyond geometry: the commands of gmsh's language that run a
// program, write or delete a file, end the program, or read another file (share/docs/
// sphGenerate.md, "Geometry from someone else"). Text only, no file access: the files a
// text reads are returned for the caller to check and scan in turn (GeometryFileCheck).
#include <string>
#include <string_view>
#include <vector>

namespace sph {

/// One command that does more than describe geometry.
struct GeoFinding {
  std::string file; // as given to the scan, for messages
  int line = 0;
  std::string command;   // the command word: SystemCall, Merge, Printf, Solver.Executable0
  std::string statement; // the statement as read, shortened: SystemCall "touch x"
  std::string effect;    // "runs a program", "writes a file", ...
};

/// A file a text reads (Include, Merge, MergeWithBoundingBox, ShapeFromFile) named by one
/// quoted string; a computed name (StrCat, a variable) is a finding instead.
struct GeoFileReference {
  std::string path; // as written
  int line = 0;
  std::string command;
  std::string statement;
};

struct GeoScan {
  std::vector<GeoFinding> findings; // in file order
  std::vector<GeoFileReference> references;
};

/// Scans `text` (named `file` in the findings). Strings are split both as gmsh 4.8 splits
/// them and with backslash escapes; a command seen either way is reported once.
GeoScan scanGeoText(std::string_view text, const std::string& file);

} // namespace sph
