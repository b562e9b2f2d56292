#pragma once
// The words, strings, numbers and symbols of gmsh's geometry language (.geo), split as gmsh's
// own lexer splits them: // and /* */ comments are skipped and "..." strings kept whole (across
// lines), so a command word inside a comment or a string is no command. gmsh 4.8 ends a string
// at the next quote, backslash or not ("a\"; SystemCall "x"; runs x); a later gmsh might read
// \" as an escaped quote, so the scanner can split both ways and check each.
#include <string>
#include <string_view>
#include <vector>

namespace sph {

struct GeoToken {
  enum class Kind { Word, String, Number, Symbol };
  Kind kind = Kind::Symbol;
  std::string text; // a string's contents without the quotes, escapes resolved
  int line = 0;
};

/// Every token of `text`. Never throws: an unterminated string or comment runs to the end of
/// the text (gmsh stops there with an error, after running what came before).
/// With `backslashEscapes`, \" and \\ inside a string are escapes instead of ending it.
std::vector<GeoToken> geoTokens(std::string_view text, bool backslashEscapes = false);

} // namespace sph
