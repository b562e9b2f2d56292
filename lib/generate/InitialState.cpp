#include "generate/InitialState.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <variant>

namespace sph {

namespace {

/// Column key of a horizontal position: bins of width dp across gravity.
struct ColumnKey {
  std::int64_t a, b;
  bool operator==(const ColumnKey&) const = default;
};
struct ColumnHash {
  std::size_t operator()(const ColumnKey& k) const {
    return std::hash<std::int64_t>()(k.a * 73856093LL ^ k.b * 19349663LL);
  }
};

struct Column {
  double waterTop = -1e300, soilTop = -1e300; // m, along "up"
  double waterRho = 0;                        // rho0 of the top water particle
};

/// Vertical = -g; the columns are bins of width dp across it, aligned with the lattice.
template <int Dim>
struct Columns {
  Vec3 up, e1, e2, origin;
  double dp;
  std::unordered_map<ColumnKey, Column, ColumnHash> map;

  Columns(const Vec<Dim>& g, double spacing, const Vec<Dim>& latticeOrigin)
      : origin(lift(latticeOrigin)), dp(spacing) {
    up = lift(-g / g.norm());
    const Vec3 helper = std::abs(up.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    e1 = Dim == 2 ? Vec3(up.y(), -up.x(), 0) : Vec3(helper.cross(up).normalized());
    e2 = up.cross(e1);
  }
  static Vec3 lift(const Vec<Dim>& x) {
    Vec3 y = Vec3::Zero();
    y.head<Dim>() = x;
    return y;
  }
  double height(const Vec<Dim>& x) const { return lift(x).dot(up); }
  // Lattice points sit at (i + 1/2) dp, hex odd rows at (i + 1) dp from the origin: the
  // quarter shift keeps both well inside one bin.
  ColumnKey key(const Vec<Dim>& x) const {
    const Vec3 r = lift(x) - origin;
    return ColumnKey{static_cast<std::int64_t>(std::floor(r.dot(e1) / dp + 0.25)),
                     Dim == 3 ? static_cast<std::int64_t>(std::floor(r.dot(e2) / dp + 0.25)) : 0};
  }
  /// The tops of each column's water and soil: the highest particle + dp/2.
  void build(const ParticleSet<Dim>& p, const MaterialTable& materials) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.role[i] == Role::Wall) continue;
      Column& c = map[key(p.position[i])];
      const double z = height(p.position[i]) + 0.5 * dp; // the top of the particle's own cell
      if (p.role[i] == Role::Water) {
        if (z > c.waterTop) {
          c.waterTop = z;
          c.waterRho = materials[p.material[i]].water().eos.rho0();
        }
      } else {
        c.soilTop = std::max(c.soilTop, z);
      }
    }
  }
};

} // namespace

template <int Dim>
void setInitialState(ParticleSet<Dim>& p, const MaterialTable& materials, const Vec<Dim>& g,
                     double dp, const Vec<Dim>& latticeOrigin, std::optional<double> waterLevel) {
  const std::size_t n = p.size();
  const double gNorm = g.norm();
  for (std::size_t i = 0; i < n; ++i) {
    if (p.role[i] == Role::Wall) continue;
    p.density[i] = materials[p.material[i]].referenceDensity();
    p.pressure[i] = 0;
    p.stress[i] = SymTensor{};
  }
  if (gNorm == 0) return;

  Columns<Dim> columns(g, dp, latticeOrigin);
  columns.build(p, materials);
  const Vec3 up = columns.up;
  const Mat3 vertical = up * up.transpose();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.role[i] == Role::Wall) continue;
    const Column& c = columns.map.at(columns.key(p.position[i]));
    const double z = columns.height(p.position[i]);
    const Material& m = materials[p.material[i]];
    if (p.role[i] == Role::Water) {
      const double rho0 = m.water().eos.rho0();
      const double pw = rho0 * gNorm * std::max(waterLevel.value_or(c.waterTop) - z, 0.0);
      p.pressure[i] = pw;
      p.density[i] = m.water().eos.density(pw);
      // The lattice cell holds compressed water: m = rho V keeps m / rho equal to the cell
      // volume, so the resting column starts in discrete equilibrium (no settling shock).
      p.mass[i] *= p.density[i] / rho0;
      continue; // its stress stays zero: the water's stress is -p I, from its pressure
    }
    const double rho = m.referenceDensity();
    const double K0 = std::visit([](const auto& soil) { return soil.restK0(); }, m.soil());
    const SoilWaterInteraction coupling = materials.interactionOf(p.material[i]);
    double sv, pw = 0.0;
    if (coupling.coupling == Coupling::Porous) {
      // Effective stress (the pore water carries its own weight and the water's load): the
      // soil above the particle weighs rho g dry, (rho - (1 - n) rho_w) g below the still
      // water's surface, its grains' buoyant weight (Terzaghi; PorousFlowBuiNguyen2017.hpp).
      const double level = waterLevel.value_or(-1e300);
      const double rhoW = materials[coupling.water].water().eos.rho0();
      const double dry = std::max(c.soilTop - std::max(z, level), 0.0);
      const double wet = std::max(std::min(c.soilTop, level) - z, 0.0);
      const double buoyant = rho - (1.0 - coupling.drag.porosity) * rhoW;
      sv = -rho * gNorm * dry - buoyant * gNorm * wet; // a dry soil: the other branch's bits
    } else {
      // Its own weight geostatically, with its model's K0, the water above isotropically: the
      // water's load is carried by the pore water, which presses in every direction (the
      // soil's surface is then at the water's pressure, SoilWaterInterface.hpp).
      const double waterAbove = c.waterTop > c.soilTop ? c.waterTop - c.soilTop : 0.0;
      pw = c.waterRho * gNorm * waterAbove;
      sv = -rho * gNorm * (c.soilTop - z);
    }
    const double sh = K0 * sv;
    const Mat3 s = (sh - pw) * Mat3::Identity() + (sv - sh) * vertical;
    p.stress[i] = SymTensor::fromMatrix(s);
    p.pressure[i] = -s.trace() / 3.0;
    p.density[i] = rho;
  }
}

template <int Dim>
std::vector<char> soilUnderWater(const ParticleSet<Dim>& p, const MaterialTable& materials,
                                 const Vec<Dim>& g, double dp, const Vec<Dim>& latticeOrigin) {
  std::vector<char> under(p.size(), 0);
  if (g.norm() == 0) return under;
  Columns<Dim> columns(g, dp, latticeOrigin);
  columns.build(p, materials);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.role[i] == Role::Soil)
      under[i] = columns.map.at(columns.key(p.position[i])).waterTop >
                 columns.height(p.position[i]) + 0.5 * dp;
  return under;
}

template void setInitialState<2>(ParticleSet<2>&, const MaterialTable&, const Vec<2>&, double,
                                 const Vec<2>&, std::optional<double>);
template void setInitialState<3>(ParticleSet<3>&, const MaterialTable&, const Vec<3>&, double,
                                 const Vec<3>&, std::optional<double>);
template std::vector<char> soilUnderWater<2>(const ParticleSet<2>&, const MaterialTable&,
                                             const Vec<2>&, double, const Vec<2>&);
template std::vector<char> soilUnderWater<3>(const ParticleSet<3>&, const MaterialTable&,
                                             const Vec<3>&, double, const Vec<3>&);

} // namespace sph
