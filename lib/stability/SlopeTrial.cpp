#include "stability/SlopeTrial.hpp"

#include "probes/Probe.hpp"
#include "solver/Simulation.hpp"
#include "stability/SafetyFactorSettings.hpp"

#include <omp.h>

#include <algorithm>
#include <sstream>
#include <variant>

namespace sph {

namespace {

template <int Dim>
std::vector<std::pair<std::uint64_t, Vec3>> soilPositions(const ParticleSet<Dim>& p) {
  std::vector<std::pair<std::uint64_t, Vec3>> s;
  for (std::size_t i = 0; i < p.owned; ++i) {
    if (p.role[i] != Role::Soil) continue;
    Vec3 x = Vec3::Zero();
    x.head<Dim>() = p.position[i];
    s.emplace_back(p.id[i], x);
  }
  std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return s;
}

template <int Dim>
SlopeTrial runTrial(CaseSetup<Dim> setup, double srf, const SafetyFactorSettings& settings) {
  SolveOptions options;
  options.writeResults = false; // the case's time folders are never touched
  options.progress = false;
  options.soilDamping = settings.damping;
  options.functions = probeFunctions(); // made (their keys checked), never sampled
  setup.control.endTime = settings.endTime;
  setStrengthReduction(setup, srf);
  std::ostringstream log;
  Simulation<Dim> sim(std::move(setup), log, options);
  SlopeTrial t;
  t.srf = srf;
  t.dp = sim.particleSpacing();
  const auto start = soilPositions<Dim>(sim.particles());
  const double wall0 = omp_get_wtime();
  try {
    sim.run();
  } catch (const RunError& e) {
    t.stopped = e.what();
  }
  t.wallSeconds = omp_get_wtime() - wall0;
  t.reachedTime = sim.time();
  const auto end = soilPositions<Dim>(sim.particles());
  for (std::size_t k = 0; k < start.size(); ++k) {
    t.soil.id.push_back(start[k].first);
    t.soil.start.push_back(start[k].second);
    t.soil.end.push_back(end[k].second); // soil particles are neither created nor removed
  }
  return t;
}

} // namespace

struct SlopeCase::Setup {
  std::variant<CaseSetup<2>, CaseSetup<3>> setup;
  SafetyFactorSettings settings;
};

SlopeCase::SlopeCase(const CaseDirectory& caseDir, const SafetyFactorSettings& settings) {
  auto s = std::make_unique<Setup>();
  if (caseDimension(caseDir) == 3)
    s->setup = readCase<3>(caseDir);
  else
    s->setup = readCase<2>(caseDir);
  s->settings = settings;
  setup_ = std::move(s);
}

SlopeCase::~SlopeCase() = default;

SlopeTrial SlopeCase::run(double srf) const {
  return std::visit([&](const auto& setup) { return runTrial(setup, srf, setup_->settings); },
                    setup_->setup);
}

int SlopeCase::dimension() const {
  return setup_->setup.index() == 0 ? 2 : 3;
}

double maxDisplacement(const SoilTrack& t) {
  double m = 0.0;
  for (std::size_t k = 0; k < t.id.size(); ++k)
    m = std::max(m, (t.end[k] - t.start[k]).norm());
  return m;
}

double maxRelativeDisplacement(const SoilTrack& t, const SoilTrack& ref) {
  double m = 0.0;
  std::size_t j = 0;
  for (std::size_t k = 0; k < t.id.size(); ++k) {
    while (j < ref.id.size() && ref.id[j] < t.id[k])
      ++j;
    if (j < ref.id.size() && ref.id[j] == t.id[k]) m = std::max(m, (t.end[k] - ref.end[j]).norm());
  }
  return m;
}

double soilHeight(const SoilTrack& t, double dp, int dimension) {
  if (t.start.empty()) return 0.0;
  const int axis = dimension - 1;
  double lo = t.start.front()[axis], hi = lo;
  for (const Vec3& x : t.start) {
    lo = std::min(lo, x[axis]);
    hi = std::max(hi, x[axis]);
  }
  return hi - lo + dp;
}

} // namespace sph
