// A program of another project that links the installed sph::core (tests/consumer/run.sh): a
// block of water with a hydrostatic pressure field, released in free fall, stepped by
// sph::Simulation. The pair forces cancel, so to round-off the total momentum is M g t and the
// centre of mass falls by g t^2 / 2 while the block spreads; every particle keeps its mass.
// Exits 1 when any of that fails.
#include "core/ParticleSet.hpp"
#include "io/CaseDirectory.hpp"
#include "io/ParticleFile.hpp"
#include "materials/TaitEOS.hpp"
#include "solver/Simulation.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace {

struct Totals {
  double mass = 0;
  sph::Vec<2> momentum = sph::Vec<2>::Zero(), centre = sph::Vec<2>::Zero();
  double width = 0; // extent in x
};

Totals totals(const sph::ParticleSet<2>& p) {
  Totals t;
  double lo = p.position[0].x(), hi = lo;
  for (std::size_t i = 0; i < p.owned; ++i) {
    t.mass += p.mass[i];
    t.momentum += p.mass[i] * p.velocity[i];
    t.centre += p.mass[i] * p.position[i];
    lo = std::min(lo, p.position[i].x());
    hi = std::max(hi, p.position[i].x());
  }
  t.centre /= t.mass;
  t.width = hi - lo;
  return t;
}

void write(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

} // namespace

int main() {
  const double dp = 0.02, g = 9.81, H = 0.2;
  const sph::TaitEOS eos{1000.0, 20.0, 7.0};
  sph::ParticleSet<2> p; // 20 x 10 water particles, at rest, the pressure of a column H deep
  p.materialNames = {"water"};
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 20; ++i) {
      const std::size_t k = p.size();
      p.resize(k + 1);
      p.id[k] = k;
      p.position[k] = sph::Vec<2>((i + 0.5) * dp, (j + 0.5) * dp);
      p.pressure[k] = eos.rho0() * g * (H - p.position[k].y());
      p.density[k] = eos.density(p.pressure[k]);
      p.mass[k] = p.density[k] * dp * dp;
      p.stress[k] = sph::SymTensor{{-p.pressure[k], -p.pressure[k], -p.pressure[k], 0, 0, 0}};
    }
  p.owned = p.size();
  std::map<std::uint64_t, double> mass;
  for (std::size_t i = 0; i < p.owned; ++i)
    mass[p.id[i]] = p.mass[i];
  const Totals start = totals(p);

  // The case the solver reads: a controlDict, gravity, the material and the particles.
  const auto dir =
      std::filesystem::temp_directory_path() / ("sphConsumer-" + std::to_string(::getpid()));
  write(dir / "system/controlDict", "endTime 1;\nwriteInterval 1;\n");
  write(dir / "constant/g", "g (0 -9.81);\n");
  write(dir / "constant/materials", "water { type water; rho0 1000; c0 20; }\n");
  sph::writeParticles<2>(dir / "0/particles", p, 0.0, 0);
  sph::SolveOptions options;
  options.writeResults = false;
  options.progress = false;
  std::ostringstream log;
  sph::Simulation<2> sim(sph::CaseDirectory(dir), log, options);
  for (int step = 0; step < 300; ++step)
    sim.advance();
  std::filesystem::remove_all(dir);

  const sph::ParticleSet<2>& q = sim.particles();
  const Totals end = totals(q);
  const double t = sim.time(), M = start.mass;
  const sph::Vec<2> momentum(0, -M * g * t),
      centre = start.centre + sph::Vec<2>(0, -0.5 * g * t * t);
  bool massKept = q.owned == p.owned;
  for (std::size_t i = 0; i < q.owned; ++i)
    massKept = massKept && mass.count(q.id[i]) && mass[q.id[i]] == q.mass[i];
  const double dP = (end.momentum - momentum).norm() / (M * g * t);
  const double dX = (end.centre - centre).norm();
  std::printf("t = %.6g s after %ld steps: %zu particles, every mass %s; momentum (%.9g %.9g) "
              "against (0 %.9g) kg m/s, relative error %.2e; centre of mass off the free fall by "
              "%.2e m; width %.4f -> %.4f m\n",
              t, sim.step(), q.owned, massKept ? "kept" : "CHANGED", end.momentum.x(),
              end.momentum.y(), momentum.y(), dP, dX, start.width, end.width);
  // The block spreads (0.6 mm): the pair forces were not zero, yet cancelled.
  const bool ok = massKept && sim.step() == 300 && dP < 1e-12 && dX < 1e-12 &&
                  end.width > start.width + 0.01 * dp;
  std::printf("%s\n", ok ? "fallingBlock: ok" : "fallingBlock: FAIL");
  return ok ? 0 : 1;
}
