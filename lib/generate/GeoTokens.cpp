#include "generate/GeoTokens.hpp"

namespace sph {

namespace {

bool isWordStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isDigit(char c) {
  return c >= '0' && c <= '9';
}
bool isWordChar(char c) {
  return isWordStart(c) || isDigit(c);
}

} // namespace

std::vector<GeoToken> geoTokens(std::string_view s, bool backslashEscapes) {
  std::vector<GeoToken> out;
  int line = 1;
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const char c = s[i];
    if (c == '\n') {
      ++line, ++i;
    } else if (c == '/' && i + 1 < n && s[i + 1] == '/') {
      while (i < n && s[i] != '\n')
        ++i;
    } else if (c == '/' && i + 1 < n && s[i + 1] == '*') {
      i += 2;
      while (i < n && !(s[i] == '*' && i + 1 < n && s[i + 1] == '/')) {
        if (s[i] == '\n') ++line;
        ++i;
      }
      i = i < n ? i + 2 : n;
    } else if (c == '"') {
      GeoToken t{GeoToken::Kind::String, {}, line};
      ++i;
      while (i < n && s[i] != '"') {
        if (backslashEscapes && s[i] == '\\' && i + 1 < n) ++i;
        if (s[i] == '\n') ++line;
        t.text.push_back(s[i++]);
      }
      ++i;
      out.push_back(std::move(t));
    } else if (isWordStart(c)) {
      const std::size_t b = i;
      while (i < n && isWordChar(s[i]))
        ++i;
      out.push_back({GeoToken::Kind::Word, std::string(s.substr(b, i - b)), line});
    } else if (isDigit(c) || (c == '.' && i + 1 < n && isDigit(s[i + 1]))) {
      const std::size_t b = i;
      while (i < n && (isDigit(s[i]) || s[i] == '.'))
        ++i;
      if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
        while (i < n && isDigit(s[i]))
          ++i;
      }
      out.push_back({GeoToken::Kind::Number, std::string(s.substr(b, i - b)), line});
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
    } else {
      // Two-character symbols that matter here: >> (append to a file) and :: (a namespace).
      const bool pair =
          i + 1 < n && ((c == '>' && s[i + 1] == '>') || (c == ':' && s[i + 1] == ':'));
      out.push_back({GeoToken::Kind::Symbol, std::string(s.substr(i, pair ? 2 : 1)), line});
      i += pair ? 2 : 1;
    }
  }
  return out;
}

} // namespace sph
