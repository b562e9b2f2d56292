#include "probes/Snapshot.hpp"

#include "io/CaseDirectory.hpp"
#include "io/Dictionary.hpp"
#include "probes/CsvTable.hpp"
#include "probes/GnuplotPlot.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace sph {

const std::vector<std::string>& SnapshotSettings::colours() {
  static const std::vector<std::string> c{"phase", "pressure", "plasticStrain", "speed"};
  return c;
}

SnapshotSettings SnapshotSettings::fromDictionary(const Dictionary& d,
                                                  const std::filesystem::path& caseRoot) {
  SnapshotSettings s;
  s.times = d.get<std::vector<double>>("times", {});
  s.colour = d.getChoice("colour", colours(), "phase");
  if (d.found("lines")) {
    std::filesystem::path f = d.get<std::string>("lines");
    if (f.is_relative()) f = caseRoot / f;
    if (!std::filesystem::is_regular_file(f))
      d.error("lines", "no such file " + f.string() + " (paths are relative to the case)");
    CsvTable::read(f);
    s.lines = f;
  }
  if (const Dictionary* w = d.findSubDict("window")) {
    const auto corner = [&](const char* key) {
      const auto c = w->get<std::vector<double>>(key);
      if (c.size() != 2) w->error(key, "give two numbers: (x vertical) in m");
      return c;
    };
    const auto lo = corner("min"), hi = corner("max");
    if (!(lo[0] < hi[0] && lo[1] < hi[1])) w->error("max", "must lie above and right of min");
    s.window = std::array<double, 4>{lo[0], lo[1], hi[0], hi[1]};
  }
  return s;
}

namespace {

// Distinct colours for materials (colour-blind-safe Okabe-Ito order).
const unsigned palette[] = {0x0072B2, 0xE69F00, 0x009E73, 0xCC79A7,
                            0xD55E00, 0x56B4E9, 0xF0E442, 0x000000};
constexpr unsigned wallGrey = 0xA0A0A0;

std::string hexColour(unsigned rgb) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%06X", rgb);
  return buf;
}

} // namespace

template <int Dim>
std::filesystem::path drawSnapshot(const ParticleSet<Dim>& p, double time, double dp,
                                   const SnapshotSettings& settings,
                                   const std::filesystem::path& folder, std::ostream& log) {
  constexpr int up = Dim - 1; // drawn: x against the vertical
  const std::string base = CaseDirectory::timeName(time) + "_" + settings.colour;
  const std::filesystem::path png = folder / (base + ".png");
  std::filesystem::create_directories(folder);
  const bool byPhase = settings.colour == "phase";

  // Walls first (grey, drawn below), then the rest with their colour value.
  std::ofstream data(folder / (base + ".dat"));
  data.precision(9);
  data << "# x " << (Dim == 2 ? "y" : "z") << " colour (" << settings.colour << ")\n";
  std::vector<char> present(p.materialNames.size(), 0);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < p.owned; ++i) {
      const bool wall = p.role[i] == Role::Wall;
      if (wall != (pass == 0)) continue;
      if (const auto& w = settings.window;
          w && (p.position[i][0] < (*w)[0] - dp || p.position[i][0] > (*w)[2] + dp ||
                p.position[i][up] < (*w)[1] - dp || p.position[i][up] > (*w)[3] + dp))
        continue;
      double c = 0;
      if (byPhase) {
        c = wall ? wallGrey : palette[p.material[i] % 8];
        if (!wall && p.material[i] < present.size()) present[p.material[i]] = 1;
      } else if (settings.colour == "pressure") {
        c = p.pressure[i];
      } else if (settings.colour == "plasticStrain") {
        c = p.plasticStrain[i];
      } else {
        c = p.velocity[i].norm();
      }
      data << p.position[i][0] << " " << p.position[i][up] << " " << c << " " << (wall ? 1 : 0)
           << "\n";
    }
    data << "\n\n"; // gnuplot data blocks: index 0 walls, index 1 the rest
  }
  data.close();

  std::ostringstream head, plot;
  // A window gets a picture of its own shape: 1600 pixels across, its height to scale plus
  // the title's and the axis labels' room.
  const auto& w = settings.window;
  const int height =
      w ? std::clamp(static_cast<int>(1600 * ((*w)[3] - (*w)[1]) / ((*w)[2] - (*w)[0])) + 200, 300,
                     1600)
        : 800;
  head << gnuplotTerminal(w ? 1600 : 1200, height) << "set output "
       << gnuplotQuote(png.filename().string()) << "\nset title "
       << gnuplotQuote("t = " + CaseDirectory::timeName(time) + " s")
       << "\nset size ratio -1\nset xlabel 'x (m)'\nset ylabel "
       << gnuplotQuote(Dim == 2 ? "y (m)" : "z (m)")
       << "\nset style fill solid noborder\nset key outside right top noenhanced\n";
  if (w)
    head << "set xrange [" << (*w)[0] << ":" << (*w)[2] << "]\nset yrange [" << (*w)[1] << ":"
         << (*w)[3] << "]\n";
  const std::string file = gnuplotQuote(base + ".dat");
  char r[48];
  std::snprintf(r, sizeof r, "(%.10g)", 0.5 * dp);
  plot << "plot " << file << " index 0 using 1:2:" << r << " with circles lc rgb '"
       << hexColour(wallGrey) << "' title 'wall'";
  if (byPhase) {
    plot << ", \\\n     " << file << " index 1 using 1:2:" << r
         << ":3 with circles lc rgb variable notitle";
    for (std::size_t m = 0; m < present.size(); ++m)
      if (present[m])
        plot << ", \\\n     keyentry with circles lc rgb '" << hexColour(palette[m % 8])
             << "' title " << gnuplotQuote(p.materialNames[m]);
  } else {
    const char* label = settings.colour == "pressure"        ? "pressure (Pa)"
                        : settings.colour == "plasticStrain" ? "plastic strain (-)"
                                                             : "speed |U| (m/s)";
    head << "set palette rgb 33,13,10\nset cblabel " << gnuplotQuote(label) << "\n";
    plot << ", \\\n     " << file << " index 1 using 1:2:" << r
         << ":3 with circles lc palette notitle";
  }
  if (settings.lines) {
    const std::filesystem::path linesData = folder / (base + ".lines.dat");
    CsvTable::read(*settings.lines).writeData(linesData);
    plot << ", \\\n     " << gnuplotQuote(linesData.filename().string())
         << " using 1:2 with lines lc rgb 'black' lw 2 title 'profile'";
  }
  plot << "\n";
  runGnuplotScript(png, head.str() + plot.str(), log);
  return png;
}

template std::filesystem::path drawSnapshot<2>(const ParticleSet<2>&, double, double,
                                               const SnapshotSettings&,
                                               const std::filesystem::path&, std::ostream&);
template std::filesystem::path drawSnapshot<3>(const ParticleSet<3>&, double, double,
                                               const SnapshotSettings&,
                                               const std::filesystem::path&, std::ostream&);

} // namespace sph
