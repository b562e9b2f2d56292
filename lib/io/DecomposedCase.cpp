#include "io/DecomposedCase.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>

namespace sph {

namespace fs = std::filesystem;

namespace {

/// 3 for "processor3"; nothing for "processor", "processor03x" or "processors".
std::optional<int> processorNumber(const std::string& name) {
  const std::string prefix = "processor";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return {};
  const std::string digits = name.substr(prefix.size());
  if (digits.size() > 6 ||
      !std::all_of(digits.begin(), digits.end(), [](unsigned char ch) { return std::isdigit(ch); }))
    return {};
  if (digits.size() > 1 && digits[0] == '0') return {}; // processor01 is no name we write
  return std::stoi(digits);
}

std::map<int, fs::path> processorFolders(const CaseDirectory& caseDir) {
  std::map<int, fs::path> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(caseDir.root(), ec))
    if (const auto k = processorNumber(entry.path().filename().string()); k && entry.is_directory())
      found[*k] = entry.path();
  if (ec) throw InputError(caseDir.root().string() + ": cannot list the folder: " + ec.message());
  return found;
}

} // namespace

std::string processorName(int subdomain) {
  return "processor" + std::to_string(subdomain);
}

std::vector<fs::path> processorDirectories(const CaseDirectory& caseDir) {
  std::vector<fs::path> dirs;
  for (const auto& [k, dir] : processorFolders(caseDir))
    dirs.push_back(dir);
  return dirs;
}

DecomposedCase decomposedCase(const CaseDirectory& caseDir) {
  DecomposedCase d;
  const std::map<int, fs::path> found = processorFolders(caseDir);
  for (int k = 0; k < static_cast<int>(found.size()); ++k) {
    if (!found.count(k))
      throw InputError(caseDir.root().string() + ": " + processorName(k) + " is missing beside " +
                       found.begin()->second.filename().string() + " ... " +
                       found.rbegin()->second.filename().string() +
                       " (a decomposed case numbers its processors from 0 without a gap)");
    d.processors.push_back(found.at(k));
  }
  if (d.processors.empty()) return d;

  std::map<std::string, std::size_t> holders; // time name -> processors holding it
  std::vector<TimeDirectory> first;
  for (std::size_t k = 0; k < d.processors.size(); ++k) {
    const std::vector<TimeDirectory> times = CaseDirectory(d.processors[k]).times();
    if (k == 0) first = times;
    for (const TimeDirectory& t : times)
      ++holders[t.name];
  }
  for (const TimeDirectory& t : first)
    if (holders[t.name] == d.processors.size()) d.times.push_back(t);
  for (const auto& [name, count] : holders)
    if (count != d.processors.size()) d.incompleteTimes.push_back(name);
  return d;
}

DecomposedCase readableDecomposedCase(const CaseDirectory& caseDir, std::ostream& out) {
  DecomposedCase d = decomposedCase(caseDir);
  if (d.empty())
    throw InputError("case '" + caseDir.root().string() +
                     "' has no processor folders (run sphDecompose first)");
  for (const std::string& name : d.incompleteTimes)
    out << "warning: time " << name << " is not in every processor folder: left out\n";
  if (d.times.empty())
    throw InputError(caseDir.root().string() + ": no time is held by all " +
                     std::to_string(d.processors.size()) + " processor folders");
  return d;
}

} // namespace sph
