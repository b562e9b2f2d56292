// The porous coupling (lib/physics/PorousFlowBuiNguyen2017.hpp): Ergun's drag pair by pair,
// the relative motion it damps at the rate of the drag law, and a saturated layer that settles
// on its buoyant weight with the water's pressure in its pores.
#include "physics/PorousFlowBuiNguyen2017.hpp"

#include "generate/PoreWater.hpp"
#include "io/ParticleFile.hpp"
#include "kernels/CubicSpline.hpp"
#include "materials/DragErgun1952.hpp"
#include "neighbours/CellList.hpp"
#include "neighbours/Reorder.hpp"
#include "probes/ProbeFixture.hpp"
#include "solver/Simulation.hpp"
#include "support/InMemoryCase.hpp"
#include "support/TankCase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

namespace sph {
namespace {

constexpr double kPorosity = 0.4, kGrain = 1e-3, kRhoW = 1000.0, kRhoS = 1600.0;

DragErgun1952 gravel() {
  DragErgun1952 d;
  d.porosity = kPorosity;
  d.grainDiameter = kGrain;
  return d;
}

/// Materials 0 water, 1 porous gravel, 2 a wall, as the solver builds them.
PhaseTable phasesOf(double c0) {
  PhaseTable t(3);
  t[0].role = Role::Water;
  t[0].rho0 = kRhoW;
  t[0].c0 = c0;
  t[0].eos = TaitEOS(kRhoW, c0, 7.0);
  t[1].role = Role::Soil;
  t[1].rho0 = kRhoS;
  t[1].porous = true;
  t[1].solidFraction = 1.0 - kPorosity;
  t[1].dragLinear = gravel().linear();
  t[1].dragQuadratic = gravel().quadratic(kRhoW);
  t[2] = t[0];
  t[2].role = Role::Wall;
  return t;
}

std::string materialsText(double c0) {
  return "water { type water; rho0 1000; c0 " + std::to_string(c0) +
         "; viscosity { alpha 0.02; } densityDiffusion { delta 0.1; } }\n"
         "gravel { type druckerPrager; rho 1600; E 1e6; nu 0.3; phi 35; psi 0; }\n"
         "interactions { water-gravel { type porous; porosity 0.4; grainDiameter 0.001; } }\n";
}

/// Gives every water particle of `p` the superficial density eps rho_w(p) of its porosity and
/// the mass of the water its lattice cell holds (the volume m / rho stays dp^2), as sphGenerate
/// does (generate/PoreWater.hpp), so that a saturated soil starts with the pore pressure it was
/// given.
void setSuperficialDensity(ParticleSet<2>& p, const std::string& materials, double h, double dp) {
  const MaterialTable table =
      MaterialTable::fromDictionary(Dictionary::fromString(materials, "materials"));
  sph::setSuperficialDensity<2>(p, table, KernelType::CubicSpline, h, dp * dp);
}

TEST(PorousFlowBuiNguyen2017, TheDragIsEqualAndOppositePairByPair) {
  // Pore water in a gravel block at random velocities of 1 m/s, no pressure, no gravity: the
  // pass adds only the drag, whose pair forces cancel to round-off (the buoyancy is zero at
  // zero pressure), and each phase's drag opposes its velocity relative to the other's.
  const double dp = 0.01, h = 1.2 * dp;
  ParticleSet<2> p;
  p.materialNames = {"water", "gravel"};
  test::addBlock<2>(p, 1, Role::Soil, {0, 0}, {1, 0}, {0, 1}, 12, 12, dp, kRhoS);
  test::addBlock<2>(p, 0, Role::Water, {0.3 * dp, 0.4 * dp}, {1, 0}, {0, 1}, 12, 12, dp,
                    kPorosity * kRhoW);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] = Vec<2>(u(random), u(random));
    p.pressure[i] = 0.0;
  }
  const PhaseTable phases = phasesOf(20.0);
  const CubicSpline<2> kernel(h);
  CellList<2> cells;
  cells.setup(Vec<2>(-0.1, -0.1), Vec<2>(0.3, 0.3), kernel.support());
  std::vector<std::uint32_t> order;
  cells.build(p.position, p.size(), order);
  Reorder<2> reorder;
  reorder.apply(p, order);
  std::vector<double> eps(p.size(), 1.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.role[i] == Role::Water) eps[i] = 0.5; // any value below 1: a water with soil around
  std::vector<Vec<2>> accel(p.size(), Vec<2>::Zero());
  const RateStats stats =
      porousFlowBuiNguyen2017<2>(kernel, cells, p, phases, eps, Vec<2>::Zero(), accel);
  Vec<2> total = Vec<2>::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    total += p.mass[i] * accel[i];
    scale += p.mass[i] * accel[i].norm();
  }
  std::printf("drag: sum m a %.3e of sum m |a| %.3e, drag rate %.1f 1/s\n", total.norm(), scale,
              stats.maxDragRate);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(total.norm(), 1e-12 * scale);
  // The drag rate: beta / (n rho_w) inside the block, at most its value for |v_r| = 2 sqrt 2.
  const double beta = gravel().linear() + gravel().quadratic(kRhoW) * 2.0 * std::sqrt(2.0);
  EXPECT_GT(stats.maxDragRate, 0.0);
  EXPECT_LT(stats.maxDragRate, 1.5 * beta / (kPorosity * kRhoW));
}

/// A saturated gravel block, no gravity and no walls, whose grains start at velocity u and
/// its pore water at rest: the relative velocity of the block's core against time.
std::vector<std::pair<double, double>> relativeVelocityDecay(double u, double endTime) {
  // 0.6 m across: the edges' sound (c0 in the pores too) reaches the core's edge 0.2 m in
  // after 0.01 s, several time constants.
  const double dp = 0.01, c0 = 20.0;
  const int cellsAcross = 60;
  ParticleSet<2> p;
  p.materialNames = {"water", "gravel"};
  test::addBlock<2>(p, 1, Role::Soil, {0, 0}, {1, 0}, {0, 1}, cellsAcross, cellsAcross, dp, kRhoS);
  test::addBlock<2>(p, 0, Role::Water, {0.5 * dp, 0.5 * dp}, {1, 0}, {0, 1}, cellsAcross - 1,
                    cellsAcross - 1, dp, kPorosity * kRhoW);
  setSuperficialDensity(p, materialsText(c0), 1.2 * dp, dp);
  for (std::size_t i = 0; i < p.size(); ++i)
    p.velocity[i] = p.role[i] == Role::Soil ? Vec<2>(u, 0.0) : Vec<2>::Zero();
  CaseSetup<2> setup = test::inMemoryCase<2>(std::move(p), materialsText(c0), Vec<2>(0, 0));
  setup.control.endTime = setup.control.writeInterval = endTime; // advance() lands on it
  setup.control.dp = dp; // the pore water's mass eps rho_w dp^2 is not the lattice's rho_w dp^2
  resolveCase(setup);
  std::ostringstream log;
  Simulation<2> sim(std::move(setup), log);
  std::vector<std::pair<double, double>> series;
  const double lo = cellsAcross * dp / 3.0, hi = 2.0 * cellsAcross * dp / 3.0;
  const auto record = [&] {
    const ParticleSet<2>& q = sim.particles();
    double vs = 0, vw = 0;
    int ns = 0, nw = 0;
    for (std::size_t i = 0; i < q.owned; ++i) {
      const Vec<2>& x = q.position[i];
      if (x.x() < lo || x.x() > hi || x.y() < lo || x.y() > hi) continue;
      if (q.role[i] == Role::Soil) {
        vs += q.velocity[i].x();
        ++ns;
      } else {
        vw += q.velocity[i].x();
        ++nw;
      }
    }
    series.emplace_back(sim.time(), vs / ns - vw / nw);
  };
  record();
  while (sim.time() < sim.control().endTime) { // lands exactly on endTime
    sim.advance();
    record();
  }
  return series;
}

TEST(PorousFlowBuiNguyen2017, TheDragDampsTheRelativeVelocityAtErgunsRate) {
  // Momentum exchange of a uniform mixture: n rho_w dv_w/dt = beta v_r = -rho_s dv_s/dt, so
  // dv_r/dt = -beta(v_r) (1/(n rho_w) + 1/rho_s) v_r, with Ergun's beta = A + B |v_r|
  // (n 0.4, d 1 mm: A = 1.35e5 Pa s/m^2, B = 1.05e6 kg/m^4). Two speeds: 0.01 m/s, where
  // the law is nearly Darcy's (B v_r / A = 0.08), and 0.2 m/s, where Forchheimer's term is
  // 1.6 times Darcy's. Over two time constants (before the sound of the block's edges reaches
  // its core) the core's relative velocity follows the law's solution within 5 % of the
  // initial speed (measured 0.1 % at both).
  const DragErgun1952 d = gravel();
  const double A = d.linear(), B = d.quadratic(kRhoW);
  const double inertia = 1.0 / (kPorosity * kRhoW) + 1.0 / kRhoS;
  for (const double u : {0.01, 0.2}) {
    const double tau = 1.0 / ((A + B * u) * inertia);
    const auto series = relativeVelocityDecay(u, 2.0 * tau);
    // The law's solution by small steps of the ODE.
    double vr = u, t = 0.0, worst = 0.0;
    std::size_t k = 0;
    const double step = tau / 2000.0;
    for (const auto& [time, simulated] : series) {
      while (t < time) {
        vr -= step * (A + B * std::abs(vr)) * inertia * vr;
        t += step;
      }
      worst = std::max(worst, std::abs(simulated - vr) / u);
      ++k;
    }
    std::printf("u %.2f m/s: tau %.2e s, %zu samples, v_r(end) %.4f (law %.4f), worst %.3f\n", u,
                tau, k, series.back().second / u, vr / u, worst);
    EXPECT_LT(worst, 0.05) << "u " << u;
    EXPECT_LT(series.back().second, 0.3 * u); // it did decay (the law: 0.15 u and 0.25 u)
  }
}

TEST(PorousFlowBuiNguyen2017, ASaturatedLayerSettlesOnItsBuoyantWeight) {
  // A gravel layer 0.1 m thick (n 0.4, 1600 kg/m^3 of grains and pores) on the floor of a
  // tank of water 0.3 m deep, its pores full and its grains without stress at the start: the
  // grains settle until they carry their buoyant weight, sigma'_v = -(rho_s - (1 - n) rho_w)
  // g d at depth d in the layer (Terzaghi), while the pore water keeps the hydrostatic
  // pressure rho_w g (H - y) (the water carries itself and no grain). Judged over the middle
  // of the tank at the layer's lower half, after 0.3 s of settling with the soil damped:
  // stress within 10 %, pore pressure within 3 %, no grain lifted above the layer.
  test::TankSpec spec;
  spec.width = spec.waterWidth = 0.2;
  spec.height = 0.4;
  spec.waterHeight = 0.3;
  spec.dp = 0.01;
  const double layer = 0.1, c0 = 20.0;
  spec.c0 = c0;
  ParticleSet<2> p = test::tankParticles(spec);
  p.materialNames = {"water", "gravel", "wall:tank"};
  const std::size_t tank = p.size();
  for (std::size_t i = 0; i < tank; ++i) {
    if (p.role[i] == Role::Wall) {
      p.material[i] = 2;
      continue;
    }
    if (p.position[i].y() > layer) continue;
    const std::size_t s = p.size(); // a grain at the pore water's place
    p.resize(s + 1);
    p.position[s] = p.position[i];
    p.role[s] = Role::Soil;
    p.material[s] = 1;
    p.density[s] = kRhoS;
    p.mass[s] = kRhoS * spec.dp * spec.dp;
    p.id[s] = s;
  }
  p.owned = p.size();
  setSuperficialDensity(p, materialsText(c0), 1.2 * spec.dp, spec.dp);
  // The tank's walls: a patch not given is a fixed free-slip wall.
  CaseSetup<2> setup = test::inMemoryCase<2>(std::move(p), materialsText(c0), Vec<2>(0, -9.81));
  setup.control.endTime = setup.control.writeInterval = 0.3;
  setup.control.dp = 0.01;
  setup.control.soilDamping = 50.0;
  setup.control.soilDampingUntil = 0.2;
  resolveCase(setup);
  std::ostringstream log;
  SolveOptions quiet;
  quiet.writeResults = quiet.progress = false;
  Simulation<2> sim(std::move(setup), log, quiet);
  sim.run();
  const ParticleSet<2>& q = sim.particles();
  const double g = 9.81, buoyant = kRhoS - (1.0 - kPorosity) * kRhoW;
  double stress = 0, stressLaw = 0, pore = 0, poreLaw = 0, top = 0;
  int ns = 0, nw = 0;
  for (std::size_t i = 0; i < q.owned; ++i) {
    const Vec<2>& x = q.position[i];
    if (q.role[i] == Role::Soil) top = std::max(top, x.y());
    if (q.role[i] == Role::Wall || x.x() < 0.05 || x.x() > 0.15 || x.y() > 0.5 * layer) continue;
    if (q.role[i] == Role::Soil) {
      stress += q.stress[i].c[1];
      stressLaw += -buoyant * g * (layer - x.y());
      ++ns;
    } else {
      pore += q.pressure[i];
      poreLaw += kRhoW * g * (spec.waterHeight - x.y());
      ++nw;
    }
  }
  std::printf("sigma'_yy %.0f Pa (Terzaghi %.0f), pore pressure %.0f Pa (hydrostatic %.0f), "
              "top grain %.4f m\n",
              stress / ns, stressLaw / ns, pore / nw, poreLaw / nw, top);
  ASSERT_GT(ns, 0);
  ASSERT_GT(nw, 0);
  EXPECT_NEAR(stress / stressLaw, 1.0, 0.10) << log.str();
  EXPECT_NEAR(pore / poreLaw, 1.0, 0.03);
  EXPECT_LT(top, layer + 0.5 * spec.dp);
}

/// A tank filled with immobile saturated gravel (n 0.4, 3 mm, Darcy's law alone: ergun (150 0))
/// whose water table starts as h + a cos(k x), k = pi / L, with the pore pressure of that mode
/// of Darcy flow: p = rho g (h - y + a cos(k x) cosh(k y) / cosh(k h)). The table's amplitude
/// against time, from the water's volume: a(t) = 2 sum V cos(k x) / (n L).
std::vector<std::pair<double, double>> waterTableDecay(double a, double endTime) {
  const double dp = 0.02, c0 = 20.0, L = 0.4, h = 0.2, top = 0.32, k = M_PI / L, g = 9.81;
  // Grains 1000 times as heavy (the porosity counts their volume m / rho0, not their mass),
  // stiff and cohesive, at their geostatic stress: the seepage cannot move them.
  const double rhoS = 1.6e6, E = 1.2e9, nu = 0.3, K0 = nu / (1.0 - nu);
  const PhaseTable phases = phasesOf(c0);
  ParticleSet<2> p;
  p.materialNames = {"water", "gravel", "wall:tank"};
  const auto add = [&](Vec<2> x, Role role, std::uint16_t material, double rho) {
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.position[i] = x;
    p.role[i] = role;
    p.material[i] = material;
    p.density[i] = rho;
    p.mass[i] = rho * dp * dp;
    p.id[i] = i;
    return i;
  };
  const int nx = static_cast<int>(std::lround(L / dp)),
            ny = static_cast<int>(std::lround(top / dp));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const Vec<2> x((i + 0.5) * dp, (j + 0.5) * dp);
      const std::size_t s = add(x, Role::Soil, 1, rhoS);
      const double sv = -rhoS * g * (top - x.y());
      p.stress[s] = SymTensor{{K0 * sv, sv, K0 * sv, 0, 0, 0}};
      if (x.y() > h + a * std::cos(k * x.x())) continue;
      const double head =
          h - x.y() + a * std::cos(k * x.x()) * std::cosh(k * x.y()) / std::cosh(k * h);
      const double pressure = kRhoW * g * head;
      const std::size_t w = add(x, Role::Water, 0, phases[0].eos.density(pressure));
      p.pressure[w] = pressure;
    }
  for (int l = 0; l < 3; ++l) { // the tank: floor and side walls, 3 layers
    const double off = (l + 0.5) * dp;
    for (int i = -3; i < nx + 3; ++i)
      add(Vec<2>((i + 0.5) * dp, -off), Role::Wall, 2, kRhoW);
    for (int j = 0; j < ny; ++j) {
      add(Vec<2>(-off, (j + 0.5) * dp), Role::Wall, 2, kRhoW);
      add(Vec<2>(L + off, (j + 0.5) * dp), Role::Wall, 2, kRhoW);
    }
  }
  p.owned = p.size();
  std::ostringstream materials;
  materials << "water { type water; rho0 1000; c0 " << c0
            << "; viscosity { alpha 0.02; } densityDiffusion { delta 0.1; } }\n"
            << "gravel { type druckerPrager; rho " << rhoS << "; E " << E << "; nu " << nu
            << "; c 1e8; phi 35; psi 0; }\n"
            << "interactions { water-gravel { type porous; porosity 0.4; grainDiameter 0.003; "
               "ergun (150 0); } }\n";
  setSuperficialDensity(p, materials.str(), 1.2 * dp, dp);
  CaseSetup<2> setup = test::inMemoryCase<2>(std::move(p), materials.str(), Vec<2>(0, -9.81));
  setup.control.endTime = setup.control.writeInterval = endTime;
  setup.control.dp = dp;
  resolveCase(setup);
  std::ostringstream log;
  Simulation<2> sim(std::move(setup), log);
  std::vector<std::pair<double, double>> series;
  const auto record = [&] {
    const ParticleSet<2>& q = sim.particles();
    double projection = 0.0;
    for (std::size_t i = 0; i < q.owned; ++i)
      if (q.role[i] == Role::Water)
        projection += q.mass[i] / kRhoW * std::cos(k * q.position[i].x()); // its water's volume
    series.emplace_back(sim.time(), 2.0 * projection / (kPorosity * L));
  };
  record();
  while (sim.time() < sim.control().endTime) {
    sim.advance();
    record();
  }
  return series;
}

TEST(PorousFlowBuiNguyen2017, AWaterTableRelaxesAtDarcysRate) {
  // Darcy flow under a free water table (the linear theory of a small mode, as for water waves
  // but with q = -K grad(head)): the amplitude decays as exp(-lambda t) with
  // lambda = (K k / n) tanh(k h), K = k_D rho_w g / mu (Ergun's k_D = 1.07e-8 m^2 for n 0.4 and
  // d 3 mm: K = 0.105 m/s), k = pi / L: with L 0.4 m and h 0.2 m, lambda = 1.89 1/s. Two
  // amplitudes, 0.02 and 0.04 m (the heads' gradients differ by 2): the decay rate fitted over
  // 0.05-0.45 s within 5 % of Darcy's.
  DragErgun1952 d = gravel();
  d.grainDiameter = 0.003;
  const double K = d.permeability() * kRhoW * 9.81 / d.dynamicViscosity;
  const double k = M_PI / 0.4, lambda = K * k / kPorosity * std::tanh(k * 0.2);
  for (const double a : {0.02, 0.04}) {
    const auto series = waterTableDecay(a, 0.45);
    double st = 0, sl = 0, stt = 0, stl = 0;
    int m = 0;
    for (const auto& [t, amp] : series) {
      if (t < 0.05 || amp <= 0.0) continue;
      const double l = std::log(amp);
      st += t;
      sl += l;
      stt += t * t;
      stl += t * l;
      ++m;
    }
    const double slope = (m * stl - st * sl) / (m * stt - st * st);
    std::printf("a %.2f m: amplitude %.4f -> %.4f m, decay rate %.3f 1/s, Darcy %.3f (%+.1f %%)\n",
                a, series.front().second, series.back().second, -slope, lambda,
                100.0 * (-slope / lambda - 1.0));
    EXPECT_NEAR(-slope / lambda, 1.0, 0.05) << "a " << a;
  }
}

} // namespace
} // namespace sph
