#pragma once
// The command line every tool shares, OpenFOAM style: single-dash long options
// (`-case DIR`, `-time 0.1:0.5`, `-latestTime`, `-help`); `--case` works as well.
//
//   ToolCommandLine cl("sphToVTK", "Writes the particles of each time as ParaView files.");
//   cl.addOptions()("fields", po::value<std::string>()->value_name("LIST"), "fields to write");
//   cl.addTimeOptions();
//   if (!cl.parse(argc, argv)) return 0; // -help was printed
//   for (const TimeDirectory& t : cl.selectedTimes()) ...
//
// Options are matched whole: "-ca" is refused rather than taken for "-case", so a typo
// never silently means something else.
#include "core/Error.hpp"
#include "io/CaseDirectory.hpp"
#include "io/TimeSelection.hpp"

#include <boost/program_options.hpp>

#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace sph {

class ToolCommandLine {
public:
  /// `purpose`: one line shown under the usage line of -help.
  ToolCommandLine(std::string tool, std::string purpose);

  /// Tool-specific options, Boost style: addOptions()("name", po::value<T>(), "text").
  boost::program_options::options_description_easy_init addOptions();
  /// Adds -time SPEC and -latestTime, for tools that read time folders.
  void addTimeOptions();
  /// Adds -threads N, for tools that run the solver: parse() then sets the OpenMP thread
  /// count (N >= 1; without it, OMP_NUM_THREADS or all cores).
  void addThreadsOption();

  /// Parses argv (argv[0] is the program). Returns false when -help was printed to `helpOut`
  /// (the tool then exits 0). Unknown options, missing or bad values and positional
  /// arguments throw InputError naming the option and pointing to -help.
  bool parse(int argc, const char* const argv[], std::ostream& helpOut = std::cout);

  const boost::program_options::variables_map& values() const { return values_; }
  const std::string& tool() const { return tool_; }

  /// The case of -case (default "."); throws InputError when it does not exist.
  CaseDirectory caseDirectory() const;
  /// caseDirectory().times() narrowed by -time / -latestTime. Throws InputError when the case
  /// has no time folder with particles, or the selection matches none.
  std::vector<TimeDirectory> selectedTimes() const;
  /// -time / -latestTime applied to other times than the case's own (a decomposed case's).
  /// Throws InputError when the selection matches none.
  std::vector<TimeDirectory> selectFrom(const std::vector<TimeDirectory>& times) const;
  /// Whether the user gave -time or -latestTime.
  bool timesSelected() const;

  /// Whether the user gave the option (a default value does not count); "case" or "-case".
  bool has(const std::string& option) const;
  /// The value of an option, given or defaulted. Throws InputError when it has neither.
  template <class T>
  T get(const std::string& option) const;

  /// The -help text: usage line, purpose, options in their single-dash form.
  void printHelp(std::ostream& out) const;

private:
  static std::string key(const std::string& option); // "-case" -> "case"
  InputError error(const std::string& message) const;

  std::string tool_;
  std::string purpose_;
  boost::program_options::options_description options_;
  boost::program_options::variables_map values_;
  bool timeOptions_ = false;
  bool threadsOption_ = false;
  std::optional<TimeSelection> timeSelection_;
};

template <class T>
T ToolCommandLine::get(const std::string& option) const {
  const auto it = values_.find(key(option));
  if (it == values_.end() || it->second.empty())
    throw error("option -" + key(option) + " is required");
  return it->second.as<T>(); // a wrong T is a programming error: boost::bad_any_cast
}

/// The line runTool prints for an error, "sphToVTK: error: <message>", on stderr after what the
/// tool printed on stdout.
void printToolError(const std::string& tool, const std::string& message);

/// Runs a tool's body, turning InputError, RunError and any std::exception into one line on
/// stderr ("sphToVTK: error: <message>") and exit status 1. Returns the status for main().
int runTool(const std::string& tool, const std::function<int()>& body);

} // namespace sph
