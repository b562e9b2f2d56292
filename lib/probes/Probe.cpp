#include "probes/Probe.hpp"

#include "core/FormatVec.hpp"
#include "io/Dictionary.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace sph {

const std::vector<std::string>& probeTypes() {
  static const std::vector<std::string> t{"waveGauge",    "slideProfile",     "points",
                                          "surfaceFront", "interpenetration", "energy"};
  return t;
}

std::string formatNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

template <int Dim>
std::string formatPoint(const Vec<Dim>& x) {
  return formatVec<Dim>(x, 10);
}

template <int Dim>
Vec<Dim> caseGravity(const std::filesystem::path& caseRoot) {
  Vec<Dim> g = Vec<Dim>::Zero();
  g[Dim - 1] = -9.81;
  const auto file = caseRoot / "constant" / "g";
  if (!std::filesystem::exists(file)) return g;
  const Dictionary d = Dictionary::fromFile(file);
  d.allowKeys(d.keys());
  return d.found("g") ? d.get<Vec<Dim>>("g") : g;
}

template <int Dim>
Probe<Dim>::Probe(std::string name, const Dictionary& dict, ProbeContext context)
    : name_(std::move(name)), context_(std::move(context)) {
  dict.getChoice("type", probeTypes());
  if (dict.found("interval")) {
    interval_ = dict.get<double>("interval");
    if (interval_ < 0) dict.error("interval", "must be >= 0 (0 samples every step)");
  }
  plot_ = dict.get<bool>("plot", false);
  reference_ = readReference(dict, "reference");
}

template <int Dim>
std::string Probe<Dim>::where(const Dictionary& dict, const std::string& key) const {
  return dict.fileOf(key) + ":" + std::to_string(dict.lineOf(key)) + ": key '" + key + "' in " +
         dict.name();
}

template <int Dim>
std::optional<std::filesystem::path> Probe<Dim>::readReference(const Dictionary& dict,
                                                               const std::string& key) const {
  if (!dict.found(key)) return std::nullopt;
  std::filesystem::path file = dict.get<std::string>(key);
  if (file.is_relative()) file = context_.caseRoot / file;
  if (!std::filesystem::is_regular_file(file))
    dict.error(key, "no such file " + file.string() + " (paths are relative to the case)");
  CsvTable::read(file); // refuse a malformed file now, not after an hours-long run
  return file;
}

template <int Dim>
std::filesystem::path Probe<Dim>::plotFolder() const {
  return context_.caseRoot / "postProcessing" / name_;
}

template <int Dim>
std::filesystem::path Probe<Dim>::folder() const {
  return plotFolder() / CaseDirectory::timeName(context_.startTime);
}

template <int Dim>
ProbeOutput& Probe<Dim>::output(const std::string& field, const std::string& description,
                                const std::vector<std::string>& probes,
                                const std::vector<std::string>& columns) {
  auto& slot = outputs_[field];
  if (!slot) {
    std::string source = context_.source;
    if (source == "sphSolve" && interval_ > 0) {
      std::ostringstream o;
      o << source << ", every " << interval_ << " s of simulated time";
      source = o.str();
    }
    slot = std::make_unique<ProbeOutput>(folder() / (field + ".dat"), description, source, probes,
                                         columns, context_.staged);
  }
  return *slot;
}

template <int Dim>
std::vector<std::filesystem::path> Probe<Dim>::seriesFiles(const std::string& field) const {
  std::vector<std::pair<double, std::filesystem::path>> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(plotFolder(), ec)) {
    const auto t = CaseDirectory::parseTime(e.path().filename().string());
    if (t && std::filesystem::is_regular_file(e.path() / (field + ".dat")))
      found.emplace_back(*t, e.path() / (field + ".dat"));
  }
  std::sort(found.begin(), found.end());
  std::vector<std::filesystem::path> files;
  for (auto& f : found)
    files.push_back(f.second);
  return files;
}

template <int Dim>
std::optional<std::filesystem::path>
Probe<Dim>::referenceData(const std::optional<std::filesystem::path>& csv,
                          const std::string& tag) const {
  if (!csv) return std::nullopt;
  const std::filesystem::path data = plotFolder() / (tag + ".reference.dat");
  std::error_code ec;
  std::filesystem::create_directories(plotFolder(), ec);
  CsvTable::read(*csv).writeData(data);
  return data;
}

template <int Dim>
void Probe<Dim>::plotField(const std::string& field, const std::string& png,
                           const std::string& title, const std::string& xlabel,
                           const std::string& ylabel,
                           const std::vector<std::pair<int, std::string>>& columns,
                           const std::string& x,
                           const std::optional<std::filesystem::path>& reference) const {
  LinePlot plot;
  plot.png = plotFolder() / (png + ".png");
  plot.title = title;
  plot.xlabel = xlabel;
  plot.ylabel = ylabel;
  const std::vector<std::filesystem::path> files = seriesFiles(field);
  if (files.empty()) {
    log() << "warning: " << name_ << ": no " << field << ".dat under " << plotFolder().string()
          << "; nothing to plot" << std::endl;
    return;
  }
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (std::size_t f = 0; f < files.size(); ++f) {
      PlotSeries s;
      s.file = files[f];
      s.x = x;
      s.y = std::to_string(columns[c].first);
      s.title = f == 0 ? columns[c].second : "";
      s.colour = static_cast<int>(c) + 1;
      plot.series.push_back(s);
    }
  if (const auto data = referenceData(reference, png)) {
    const CsvTable table = CsvTable::read(*reference);
    for (std::size_t k = 1; k < table.columns(); ++k) {
      PlotSeries s;
      s.file = *data;
      s.x = "1";
      s.y = std::to_string(k + 1);
      s.style = "points";
      s.colour = static_cast<int>(k);
      s.title = k < table.header.size() ? table.header[k] + " (reference)" : "reference";
      plot.series.push_back(s);
    }
  }
  plotLines(plot, log());
}

template class Probe<2>;
template class Probe<3>;
template std::string formatPoint<2>(const Vec<2>&);
template std::string formatPoint<3>(const Vec<3>&);
template Vec<2> caseGravity<2>(const std::filesystem::path&);
template Vec<3> caseGravity<3>(const std::filesystem::path&);

} // namespace sph
