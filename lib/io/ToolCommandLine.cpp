#include "io/ToolCommandLine.hpp"

#include <algorithm>
#include <omp.h>
#include <sstream>

namespace sph {

namespace po = boost::program_options;

ToolCommandLine::ToolCommandLine(std::string tool, std::string purpose)
    : tool_(std::move(tool)), purpose_(std::move(purpose)) {
  options_.add_options()                                                        //
      ("case", po::value<std::string>()->default_value(".")->value_name("DIR"), //
       "case directory")                                                        //
      ("help", "print this help and exit");
}

po::options_description_easy_init ToolCommandLine::addOptions() {
  return options_.add_options();
}

void ToolCommandLine::addTimeOptions() {
  if (timeOptions_) return;
  timeOptions_ = true;
  options_.add_options()                                          //
      ("time", po::value<std::string>()->value_name("SPEC"),      //
       "times to process: '0.1', '0.1,0.3', '0.1:0.5', ':0.2,1'") //
      ("latestTime", po::bool_switch(), "only the latest time");
}

void ToolCommandLine::addThreadsOption() {
  if (threadsOption_) return;
  threadsOption_ = true;
  options_.add_options()("threads", po::value<int>()->value_name("N"),
                         "OpenMP threads (default: OMP_NUM_THREADS or all cores)");
}

std::string ToolCommandLine::key(const std::string& option) {
  const auto first = option.find_first_not_of('-');
  return first == std::string::npos ? option : option.substr(first);
}

InputError ToolCommandLine::error(const std::string& message) const {
  return InputError(message + " (see '" + tool_ + " -help')");
}

bool ToolCommandLine::parse(int argc, const char* const argv[], std::ostream& helpOut) {
  namespace style = po::command_line_style;
  // Single-dash long options as in OpenFOAM; no guessing, so "-ca" is not taken for "-case".
  const int cmdStyle = (style::default_style | style::allow_long_disguise) & ~style::allow_guessing;
  values_.clear();
  timeSelection_.reset();
  po::parsed_options parsed(&options_);
  try {
    parsed = po::command_line_parser(argc, argv).options(options_).style(cmdStyle).run();
  } catch (const po::unknown_option& e) {
    throw error("unknown option '" + e.get_option_name() + "'");
  } catch (const po::invalid_command_line_syntax& e) {
    const std::string name = "-" + key(e.get_option_name());
    if (e.kind() == po::invalid_command_line_syntax::missing_parameter)
      throw error("option " + name + " needs a value");
    if (e.kind() == po::invalid_command_line_syntax::extra_parameter)
      throw error("option " + name + " takes no value");
    throw error(std::string(e.what()));
  } catch (const po::error& e) {
    throw error(e.what());
  }
  // Without a positional description Boost keeps stray words as unnamed options.
  for (const po::option& opt : parsed.options)
    if (opt.string_key.empty() || opt.position_key >= 0)
      throw error("unexpected argument '" +
                  (opt.original_tokens.empty() ? std::string() : opt.original_tokens.front()) +
                  "': options start with '-'");
  try {
    po::store(parsed, values_);
    if (values_.count("help")) {
      printHelp(helpOut);
      return false;
    }
    po::notify(values_);
  } catch (const po::error_with_option_name& e) {
    // e.what() names the option in "--" form; messages use the single-dash form.
    std::string message = e.what();
    for (auto pos = message.find("'--"); pos != std::string::npos; pos = message.find("'--", pos))
      message.erase(pos + 1, 1);
    throw error(message);
  } catch (const po::error& e) {
    throw error(e.what());
  }
  if (timeOptions_ && has("time")) timeSelection_ = TimeSelection::parse(get<std::string>("time"));
  if (threadsOption_ && has("threads")) {
    const int n = get<int>("threads");
    if (n < 1) throw InputError("-threads must be at least 1");
    omp_set_num_threads(n);
  }
  return true;
}

CaseDirectory ToolCommandLine::caseDirectory() const {
  return CaseDirectory(get<std::string>("case"));
}

std::vector<TimeDirectory> ToolCommandLine::selectedTimes() const {
  const CaseDirectory dir = caseDirectory();
  const auto all = dir.times();
  if (all.empty())
    throw InputError("case '" + dir.root().string() +
                     "' has no time directory with a particles file");
  return selectFrom(all);
}

std::vector<TimeDirectory>
ToolCommandLine::selectFrom(const std::vector<TimeDirectory>& times) const {
  const bool latestOnly = timeOptions_ && get<bool>("latestTime");
  return selectTimes(times, timeSelection_, latestOnly);
}

bool ToolCommandLine::timesSelected() const {
  return timeOptions_ && (has("time") || has("latestTime"));
}

bool ToolCommandLine::has(const std::string& option) const {
  const auto it = values_.find(key(option));
  if (it == values_.end() || it->second.empty() || it->second.defaulted()) return false;
  // A switch is "given" only when set: bool_switch stores false otherwise.
  if (const bool* flag = boost::any_cast<bool>(&it->second.value())) return *flag;
  return true;
}

void ToolCommandLine::printHelp(std::ostream& out) const {
  out << "Usage: " << tool_ << " [OPTIONS]\n\n" << purpose_ << "\n\nOptions:\n";
  std::vector<std::pair<std::string, std::string>> rows;
  std::size_t width = 0;
  for (const auto& opt : options_.options()) {
    std::string left = "  -" + opt->long_name();
    if (const std::string param = opt->format_parameter(); !param.empty()) left += " " + param;
    width = std::max(width, left.size());
    rows.emplace_back(left, opt->description());
  }
  // One screen: descriptions wrapped at 80 columns beside the option column.
  const std::size_t column = width + 2;
  const std::size_t textWidth = column + 30 < 80 ? 80 - column : 30;
  for (const auto& [left, text] : rows) {
    out << left << std::string(column - left.size(), ' ');
    std::istringstream words(text);
    std::string word;
    std::size_t used = 0;
    while (words >> word) {
      if (used > 0 && used + 1 + word.size() > textWidth) {
        out << '\n' << std::string(column, ' ');
        used = 0;
      } else if (used > 0) {
        out << ' ';
        ++used;
      }
      out << word;
      used += word.size();
    }
    out << '\n';
  }
}

void printToolError(const std::string& tool, const std::string& message) {
  std::cout.flush(); // the error line comes after whatever the tool printed
  std::cerr << tool << ": error: " << message << std::endl;
}

int runTool(const std::string& tool, const std::function<int()>& body) {
  const auto fail = [&](const std::string& message) {
    printToolError(tool, message);
    return 1;
  };
  try {
    return body();
  } catch (const std::exception& e) { // InputError and RunError alike: the message says it all
    return fail(e.what());
  } catch (...) {
    return fail("unknown error");
  }
}

} // namespace sph
