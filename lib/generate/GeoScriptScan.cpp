#include "generate/GeoScriptScan.hpp"

#include "generate/GeoTokens.hpp"

#include <algorithm>
#include <set>
#include <tuple>

namespace sph {

namespace {

using Kind = GeoToken::Kind;

/// gmsh 4.8's commands that act outside the geometry, by their word.
struct CommandRule {
  const char* word;
  const char* effect;
};
constexpr CommandRule refused[] = {
    {"SystemCall", "runs a program"},
    {"System", "runs a program"},
    {"NonBlockingSystemCall", "runs a program"},
    {"OnelabRun", "runs a program (a ONELAB client)"},
    {"Save", "writes a file"},
    {"Print", "writes a file"},
    {"CreateDir", "creates a folder"},
    {"DeleteFile", "deletes a file"},
    {"RenameFile", "renames a file"},
    {"Exit", "ends the program"},
    {"Abort", "ends the program"},
};
constexpr const char* fileReaders[] = {"Include", "Merge", "MergeWithBoundingBox", "ShapeFromFile"};
constexpr const char* messagePrinters[] = {"Printf", "Error", "Warning"};

bool isSymbol(const GeoToken& t, const char* s) {
  return t.kind == Kind::Symbol && t.text == s;
}

/// For every token, the index one past its statement: the next ';' at the token's bracket
/// depth, or the end. One pass each way, so that a text without ';' costs no more than any
/// other (a file from someone else must not make the scan hang).
std::vector<std::size_t> statementEnds(const std::vector<GeoToken>& t) {
  std::vector<int> depth(t.size());
  int d = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i].kind == Kind::Symbol) {
      const char c = t[i].text[0];
      if (c == ')' || c == '}' || c == ']') d = std::max(0, d - 1);
      depth[i] = d;
      if (c == '(' || c == '{' || c == '[') ++d;
    } else {
      depth[i] = d;
    }
  }
  std::vector<std::size_t> ends(t.size()), nextAt(t.size() + 1, t.size());
  for (std::size_t i = t.size(); i-- > 0;) {
    if (isSymbol(t[i], ";")) nextAt[std::size_t(depth[i])] = i + 1;
    ends[i] = nextAt[std::size_t(depth[i])];
  }
  return ends;
}

/// For every '(' the index of its ')', or the end when it has none; one pass with a stack.
std::vector<std::size_t> matchingParentheses(const std::vector<GeoToken>& t) {
  std::vector<std::size_t> close(t.size(), t.size()), open;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (isSymbol(t[i], "(")) open.push_back(i);
    if (isSymbol(t[i], ")") && !open.empty()) {
      close[open.back()] = i;
      open.pop_back();
    }
  }
  return close;
}

std::string statementText(const std::vector<GeoToken>& t, std::size_t b, std::size_t e) {
  std::string s;
  for (std::size_t i = b; i < e && s.size() < 80; ++i) {
    if (isSymbol(t[i], ";")) break;
    if (!s.empty() && t[i].kind != Kind::Symbol && t[i - 1].kind != Kind::Symbol) s += ' ';
    if (!s.empty() && (isSymbol(t[i], ">") || isSymbol(t[i], ">>"))) s += ' ';
    s += t[i].kind == Kind::String ? '"' + t[i].text + '"' : t[i].text;
    if (isSymbol(t[i], ">") || isSymbol(t[i], ">>") || isSymbol(t[i], ",")) s += ' ';
  }
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

template <std::size_t N>
bool oneOf(const std::string& w, const char* const (&words)[N]) {
  return std::any_of(std::begin(words), std::end(words), [&](const char* x) { return w == x; });
}

/// An option gmsh reads as a program or a file to write: Solver.Executable0, *.FileName
/// options, General.SaveOptions and General.SaveSession (written when gmsh quits).
bool isProgramOrFileOption(const std::vector<GeoToken>& t, std::size_t i) {
  if (i < 2 || !isSymbol(t[i - 1], ".") || t[i - 2].kind != Kind::Word) return false;
  const std::string& w = t[i].text;
  const bool fileName = w.size() >= 8 && w.compare(w.size() - 8, 8, "FileName") == 0;
  const bool saved = t[i - 2].text == "General" && (w == "SaveOptions" || w == "SaveSession");
  return t[i - 2].text == "Solver" || fileName || saved;
}

void scanTokens(const std::vector<GeoToken>& t, const std::string& file, GeoScan& out) {
  const std::vector<std::size_t> ends = statementEnds(t), close = matchingParentheses(t);
  auto symbolAt = [&](std::size_t k, const char* s) { return k < t.size() && isSymbol(t[k], s); };
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i].kind != Kind::Word) continue;
    const std::string& w = t[i].text;
    // Struct members and options (a.SystemCall, Mesh.Save) are no commands; a variable
    // assigned (System = 1;) is none either.
    const bool member = i > 0 && (isSymbol(t[i - 1], ".") || isSymbol(t[i - 1], "::"));
    const bool assigned = i + 1 < t.size() && isSymbol(t[i + 1], "=") &&
                          !(i + 2 < t.size() && isSymbol(t[i + 2], "="));
    const std::size_t end = ends[i];
    auto find = [&](const std::string& command, const std::string& effect) {
      out.findings.push_back({file, t[i].line, command, statementText(t, i, end), effect});
    };
    if (member) {
      if (isProgramOrFileOption(t, i))
        out.findings.push_back(
            {file, t[i].line, t[i - 2].text + "." + w, statementText(t, i - 2, end),
             t[i - 2].text == "Solver" ? "names a program to run" : "names a file to write"});
      continue;
    }
    if (assigned) continue;
    for (const CommandRule& r : refused)
      if (w == r.word) find(w, r.effect);
    // Printf("...") > "file"; and >> "file": a '>' right after the closing parenthesis.
    if (oneOf(w, messagePrinters) && symbolAt(i + 1, "(") &&
        (symbolAt(close[i + 1] + 1, ">") || symbolAt(close[i + 1] + 1, ">>")))
      find(w, "writes a file");
    if (oneOf(w, fileReaders)) {
      // The argument: one quoted string, in parentheses for ShapeFromFile.
      std::size_t b = i + 1, e = end;
      if (e > b && isSymbol(t[e - 1], ";")) --e;
      if (b < e && isSymbol(t[b], "(") && isSymbol(t[e - 1], ")")) ++b, --e;
      if (w == "ShapeFromFile") { // an expression: its call ends at the matching ')'
        b = i + 2;
        e = symbolAt(i + 1, "(") ? close[i + 1] : i + 1;
      }
      if (e == b + 1 && t[b].kind == Kind::String)
        out.references.push_back({t[b].text, t[i].line, w, statementText(t, i, end)});
      else
        find(w, "reads a file whose name is computed (give it as one quoted string)");
    }
  }
}

} // namespace

GeoScan scanGeoText(std::string_view text, const std::string& file) {
  GeoScan a, b;
  scanTokens(geoTokens(text, false), file, a);
  scanTokens(geoTokens(text, true), file, b);
  // The union of both splittings, each command once, in line order.
  auto merge = [](auto& into, const auto& from) {
    std::set<std::tuple<int, std::string, std::string>> seen;
    for (const auto& x : into)
      seen.emplace(x.line, x.command, x.statement);
    for (const auto& x : from)
      if (seen.emplace(x.line, x.command, x.statement).second) into.push_back(x);
    std::stable_sort(into.begin(), into.end(),
                     [](const auto& x, const auto& y) { return x.line < y.line; });
  };
  merge(a.findings, b.findings);
  merge(a.references, b.references);
  return a;
}

} // namespace sph
