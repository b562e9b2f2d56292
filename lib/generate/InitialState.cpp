#include "generate/InitialState.hpp"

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

} // namespace

template <int Dim>
void setInitialState(ParticleSet<Dim>& p, const MaterialTable& materials, const Vec<Dim>& g,
                     double dp, const Vec<Dim>& latticeOrigin) {
  const std::size_t n = p.size();
  const double gNorm = g.norm();
  for (std::size_t i = 0; i < n; ++i) {
    if (p.role[i] == Role::Wall) continue;
    p.density[i] = materials[p.material[i]].referenceDensity();
    p.pressure[i] = 0;
    p.stress[i] = SymTensor{};
  }
  if (gNorm == 0) return;

  // Vertical = -g; horizontal axes e1 (and e2 in 3D) span the plane across it.
  Vec3 up = Vec3::Zero();
  up.head<Dim>() = -g / gNorm;
  const Vec3 helper = std::abs(up.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 e1 = Dim == 2 ? Vec3(up.y(), -up.x(), 0) : Vec3(helper.cross(up).normalized());
  const Vec3 e2 = up.cross(e1);
  auto lift = [](const Vec<Dim>& x) {
    Vec3 y = Vec3::Zero();
    y.head<Dim>() = x;
    return y;
  };
  // Lattice points sit at (i + 1/2) dp, hex odd rows at (i + 1) dp from the origin: the
  // quarter shift keeps both well inside one bin.
  const Vec3 o = lift(latticeOrigin);
  auto key = [&](const Vec3& x) {
    return ColumnKey{static_cast<std::int64_t>(std::floor((x - o).dot(e1) / dp + 0.25)),
                     Dim == 3 ? static_cast<std::int64_t>(std::floor((x - o).dot(e2) / dp + 0.25))
                              : 0};
  };

  std::unordered_map<ColumnKey, Column, ColumnHash> columns;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.role[i] == Role::Wall) continue;
    const Vec3 x = lift(p.position[i]);
    Column& c = columns[key(x)];
    const double z = x.dot(up) + 0.5 * dp; // the top of the particle's own cell
    if (p.role[i] == Role::Water) {
      if (z > c.waterTop) {
        c.waterTop = z;
        c.waterRho = materials[p.material[i]].water().eos.rho0();
      }
    } else {
      c.soilTop = std::max(c.soilTop, z);
    }
  }

  const Mat3 vertical = up * up.transpose();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.role[i] == Role::Wall) continue;
    const Vec3 x = lift(p.position[i]);
    const Column& c = columns.at(key(x));
    const double z = x.dot(up);
    const Material& m = materials[p.material[i]];
    if (p.role[i] == Role::Water) {
      const double pw = m.water().eos.rho0() * gNorm * (c.waterTop - z);
      p.pressure[i] = pw;
      p.density[i] = m.water().eos.density(pw);
      // The lattice cell holds compressed water: m = rho V keeps m / rho equal to the cell
      // volume, so the resting column starts in discrete equilibrium (no settling shock).
      p.mass[i] *= p.density[i] / m.water().eos.rho0();
      const Mat3 s = -pw * Mat3::Identity();
      p.stress[i] = SymTensor::fromMatrix(s);
    } else {
      // Its own weight geostatically, with its model's K0, the water above isotropically: the
      // water's load is carried by the pore water, which presses in every direction (the
      // soil's surface is then at the water's pressure, SoilWaterInterface.hpp).
      const double rho = m.referenceDensity();
      const double K0 = std::visit([](const auto& soil) { return soil.restK0(); }, m.soil());
      const double waterAbove = c.waterTop > c.soilTop ? c.waterTop - c.soilTop : 0.0;
      const double pw = c.waterRho * gNorm * waterAbove;
      const double sv = -rho * gNorm * (c.soilTop - z);
      const double sh = K0 * sv;
      const Mat3 s = (sh - pw) * Mat3::Identity() + (sv - sh) * vertical;
      p.stress[i] = SymTensor::fromMatrix(s);
      p.pressure[i] = -s.trace() / 3.0;
      p.density[i] = rho;
    }
  }
}

template void setInitialState<2>(ParticleSet<2>&, const MaterialTable&, const Vec<2>&, double,
                                 const Vec<2>&);
template void setInitialState<3>(ParticleSet<3>&, const MaterialTable&, const Vec<3>&, double,
                                 const Vec<3>&);

} // namespace sph
