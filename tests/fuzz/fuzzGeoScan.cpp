// libFuzzer target: the scanner of gmsh geometry text (GeoTokens, GeoScriptScan) that decides,
// before gmsh sees a file, whether it runs programs or reads outside the case. Any text may
// be scanned; nothing may crash, hang or trip AddressSanitizer / UndefinedBehaviorSanitizer,
// and every finding and file reference points at a line of the text.
// Built by share/scripts/fuzz.sh (SPH_FUZZ=ON, clang); share/docs/reliability.md.
#include "generate/GeoScriptScan.hpp"
#include "generate/GeoTokens.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const int lines = 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  for (bool escapes : {false, true})
    for (const sph::GeoToken& t : sph::geoTokens(text, escapes))
      if (t.line < 1 || t.line > lines) std::abort();
  const sph::GeoScan scan = sph::scanGeoText(text, "fuzz.geo");
  for (const sph::GeoFinding& f : scan.findings)
    if (f.line < 1 || f.line > lines || f.command.empty() || f.effect.empty()) std::abort();
  for (const sph::GeoFileReference& r : scan.references)
    if (r.line < 1 || r.line > lines) std::abort();
  return 0;
}
