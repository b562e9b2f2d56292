#include "solver/Simulation.hpp"

#include "io/ParticleFile.hpp"
#include "probes/Probe.hpp"
#include "probes/ProbeFixture.hpp"
#include "support/InputErrorOf.hpp"
#include "support/TankCase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include <sstream>

namespace sph {
namespace {

// Mean pressure of the water particles within `band` above the tank bottom.
double bottomPressure(const ParticleSet<2>& p, double band) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < p.owned; ++i)
    if (p.role[i] == Role::Water && p.position[i][1] < band) {
      sum += p.pressure[i];
      ++n;
    }
  return sum / n;
}

// Mechanical plus internal energy of the water: kinetic, potential (datum y = 0) and the
// Tait internal energy e(rho) = B/rho0 [ (rho/rho0)^(gamma-1)/(gamma-1) + rho0/rho -
// gamma/(gamma-1) ] (zero at rho0), whose derivative de/drho = p/rho^2 closes the energy balance.
double waterEnergy(const ParticleSet<2>& p, const test::TankSpec& s) {
  const double B = s.rho0 * s.c0 * s.c0 / 7.0, gamma = 7.0;
  double E = 0;
  for (std::size_t i = 0; i < p.owned; ++i) {
    if (p.role[i] != Role::Water) continue;
    const double r = p.density[i] / s.rho0;
    const double e =
        B / s.rho0 * (std::pow(r, gamma - 1) / (gamma - 1) + 1 / r - gamma / (gamma - 1));
    E += p.mass[i] * (0.5 * p.velocity[i].squaredNorm() + s.g * p.position[i][1] + e);
  }
  return E;
}

// The full tank of the moving-wall tests: H = 0.5 m of water 0.5 m wide, dp 0.025, c0 40.
test::TankSpec fullTank(double endTime) {
  test::TankSpec spec;
  spec.width = spec.waterWidth = 0.5;
  spec.height = 0.6;
  spec.waterHeight = 0.5;
  spec.dp = 0.025;
  spec.c0 = 40.0;
  spec.endTime = endTime;
  spec.writeInterval = endTime;
  return spec;
}

// Gives a tank case's walls a motion table: `rows` into constant/tank.dat, `keys` beside it.
void moveTheTank(const std::filesystem::path& dir, const std::string& rows,
                 const std::string& keys) {
  test::writeText(dir / "constant/tank.dat", rows);
  test::writeText(dir / "constant/wallPatches",
                  "tank { slip freeSlip; motion { type table; file \"constant/tank.dat\"; " + keys +
                      " } }\n");
}

void runCase(const std::filesystem::path& dir, std::ostringstream& log) {
  CaseDirectory c(dir);
  Simulation<2> sim(c, log);
  sim.run();
}

// The largest differences of `moving`'s water from `rest`'s, seen from a tank displaced by
// `shift` and moving at `vTank`.
struct TankFrameDifference {
  double pressure = 0, velocity = 0, position = 0;
};

TankFrameDifference differenceInTankFrame(const ParticleSet<2>& rest, const ParticleSet<2>& moving,
                                          const Vec<2>& shift, const Vec<2>& vTank) {
  std::vector<std::size_t> byId(rest.size());
  for (std::size_t i = 0; i < rest.size(); ++i)
    byId[rest.id[i]] = i;
  TankFrameDifference d;
  for (std::size_t i = 0; i < moving.owned; ++i) {
    if (moving.role[i] != Role::Water) continue;
    const std::size_t k = byId[moving.id[i]];
    d.pressure = std::max(d.pressure, std::abs(moving.pressure[i] - rest.pressure[k]));
    d.velocity = std::max(d.velocity, (moving.velocity[i] - vTank - rest.velocity[k]).norm());
    d.position = std::max(d.position, (moving.position[i] - shift - rest.position[k]).norm());
  }
  return d;
}

// Runs the tank at rest and the moving one, then expects their water to agree at `time` in
// the moving tank's frame (displaced by `shift`, moving at `vTank`) within 1e-4 of
// `pressureScale`, 1e-4 m/s and 1e-4 dp; prints the differences as `what`. Removes both.
void expectSameInTheTankFrame(const char* what, const std::filesystem::path& restDir,
                              const std::filesystem::path& movingDir, const std::string& time,
                              const Vec<2>& shift, const Vec<2>& vTank, double pressureScale,
                              double dp) {
  std::ostringstream log;
  runCase(restDir, log);
  runCase(movingDir, log);
  const TankFrameDifference d =
      differenceInTankFrame(readParticles<2>(restDir / time / "particles"),
                            readParticles<2>(movingDir / time / "particles"), shift, vTank);
  std::printf("%s: pressure %.3e of its scale, velocity %.3e m/s, position %.3e dp\n", what,
              d.pressure / pressureScale, d.velocity, d.position / dp);
  EXPECT_LT(d.pressure, 1e-4 * pressureScale) << log.str();
  EXPECT_LT(d.velocity, 1e-4);
  EXPECT_LT(d.position, 1e-4 * dp);
  std::filesystem::remove_all(restDir);
  std::filesystem::remove_all(movingDir);
}

TEST(Simulation, HydrostaticColumnKeepsItsBottomPressure) {
  // cases/hydrostatic2D, coarse: H = 0.5 m, dp = 0.025 m, c0 = 40 m/s, 2 s.
  // Reference rho g (H - y) at the mean height of the two bottom rows; tolerance 2 %.
  test::TankSpec spec;
  spec.width = 0.5;
  spec.waterWidth = 0.5;
  spec.height = 0.6;
  spec.waterHeight = 0.5;
  spec.dp = 0.025;
  spec.c0 = 40.0; // 18 sqrt(g H): the density stays within 0.3 % of rho0
  spec.endTime = 2.0;
  spec.writeInterval = 1.0;
  const auto dir = test::writeTankCase("hydrostatic", spec);
  CaseDirectory caseDir(dir);
  std::ostringstream log;
  Simulation<2> sim(caseDir, log);
  // Mass is conserved exactly: every particle keeps its own mass (compared by id).
  std::vector<double> mass0(sim.particles().size());
  for (std::size_t i = 0; i < mass0.size(); ++i)
    mass0[sim.particles().id[i]] = sim.particles().mass[i];
  const double energy0 = waterEnergy(sim.particles(), spec);
  sim.run();
  EXPECT_NEAR(sim.time(), 2.0, 1e-12);
  // Energy: the column at rest may only lose what the viscosity dissipates of the initial
  // settling; bound 1e-4 of its potential energy M g H / 2 (2.4e-6 measured).
  const double potential =
      spec.rho0 * spec.waterWidth * spec.waterHeight * spec.g * 0.5 * spec.waterHeight;
  const double drift = std::abs(waterEnergy(sim.particles(), spec) - energy0) / potential;
  std::printf("hydrostatic: energy drift %.3e of M g H / 2 over 2 s\n", drift);
  EXPECT_LT(drift, 1e-4) << "E0 " << energy0 << " E " << waterEnergy(sim.particles(), spec);
  const ParticleSet<2>& p = sim.particles();
  const double band = 2 * spec.dp;
  const double expected = spec.rho0 * spec.g * (spec.waterHeight - spec.dp); // rows at dp/2, 3dp/2
  std::ostringstream profile;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::abs(p.position[i][0] - 0.2625) < 0.01)
      profile << p.position[i][1] << " " << p.pressure[i] << " " << p.density[i] << " "
              << spec.rho0 * spec.g * (spec.waterHeight - p.position[i][1]) << "\n";
  EXPECT_NEAR(bottomPressure(p, band), expected, 0.02 * expected) << log.str() << profile.str();
  ASSERT_EQ(p.size(), mass0.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    ASSERT_EQ(p.mass[i], mass0[p.id[i]]);
  for (std::size_t i = 0; i < p.owned; ++i)
    if (p.role[i] == Role::Water) {
      EXPECT_GT(p.position[i][1], 0.0);
      EXPECT_GT(p.position[i][0], 0.0);
      EXPECT_LT(p.position[i][0], spec.width);
    }
  EXPECT_TRUE(std::filesystem::exists(dir / "1/particles"));
  EXPECT_TRUE(std::filesystem::exists(dir / "2/particles"));
  std::filesystem::remove_all(dir);
}

TEST(Simulation, ResumedRunEqualsStraightRun) {
  // Stop at 0.05 s, resume with startFrom latestTime to 0.1 s: same state to round-off
  // (here bitwise: same step sequence and summation order), for both integrators, and with
  // the tank accelerated and turned by a velocity table. Leapfrog was 2e-7 m off before it
  // re-evaluated its rates after each write, as a resume does; the moving tank 3e-6 off before
  // the walls' accelerations were permuted with the particles (they stayed in their array
  // places across the cell sort, so walls read other particles' entries).
  for (const auto& [integrator, turning] : {std::pair<std::string, bool>{"symplectic", false},
                                            {"leapfrog", false},
                                            {"symplectic", true},
                                            {"leapfrog", true}}) {
    test::TankSpec spec;
    spec.waterWidth = 0.3;
    spec.waterHeight = 0.3;
    spec.width = 0.6;
    spec.height = 0.4;
    spec.dp = 0.02;
    spec.endTime = 0.1;
    spec.writeInterval = 0.05;
    spec.extraControl = "integrator " + integrator + ";\ndomain { min (-2 -2); max (3 3); }\n";
    const auto moveTank = [&](const std::filesystem::path& dir) {
      if (turning)
        moveTheTank(dir, "0 0 0 0\n0.2 0.5 0.2 20\n", "quantity velocity; origin (0.3 0.2);");
    };
    const auto straightDir = test::writeTankCase("straight", spec);
    moveTank(straightDir);
    std::ostringstream log;
    {
      CaseDirectory c(straightDir);
      Simulation<2> sim(c, log);
      sim.run();
    }
    spec.endTime = 0.05;
    const auto resumedDir = test::writeTankCase("resumed", spec);
    moveTank(resumedDir);
    {
      CaseDirectory c(resumedDir);
      Simulation<2> sim(c, log);
      sim.run();
    }
    test::writeText(resumedDir / "system/controlDict",
                    "startFrom latestTime;\nendTime 0.1;\nwriteInterval 0.05;\nlogInterval "
                    "1000;\n" +
                        spec.extraControl);
    {
      CaseDirectory c(resumedDir);
      Simulation<2> sim(c, log);
      EXPECT_NEAR(sim.time(), 0.05, 1e-15);
      sim.run();
    }
    ParticleFileInfo a, b;
    const ParticleSet<2> pa = readParticles<2>(straightDir / "0.1/particles", &a);
    const ParticleSet<2> pb = readParticles<2>(resumedDir / "0.1/particles", &b);
    EXPECT_EQ(a.step, b.step);
    ASSERT_EQ(pa.size(), pb.size());
    double maxDiff = 0;
    for (std::size_t i = 0; i < pa.size(); ++i) {
      ASSERT_EQ(pa.id[i], pb.id[i]);
      maxDiff = std::max(maxDiff, (pa.position[i] - pb.position[i]).norm());
      maxDiff = std::max(maxDiff, (pa.velocity[i] - pb.velocity[i]).norm());
    }
    EXPECT_LE(maxDiff, 1e-12) << integrator << (turning ? ", turning tank" : "");
    std::filesystem::remove_all(straightDir);
    std::filesystem::remove_all(resumedDir);
  }
}

TEST(Simulation, TimeAdvancesByTheStepsTheParticlesTake) {
  // A drop far from everything falls freely: v = -g t and y = y0 - g t^2 / 2, which both
  // integrators follow exactly under a constant acceleration, at every written time. The
  // steps that approach a write are split evenly; the time once jumped to the write time on
  // the first half of that split, so the written times ran ahead of the physics by about
  // 0.65 dt per write (1.5e-3 m/s at the first write here).
  for (const char* integrator : {"symplectic", "leapfrog"}) {
    test::TankSpec spec;
    spec.waterWidth = 0.2;
    spec.waterHeight = 0.1;
    spec.endTime = 0.2;
    spec.writeInterval = 0.05;
    spec.extraControl = std::string("integrator ") + integrator + ";\n";
    const auto dir = test::writeTankCase("freeFall", spec);
    ParticleSet<2> p = readParticles<2>(dir / "0/particles");
    const std::size_t drop = 0; // a water particle, lifted into the empty half of the tank
    ASSERT_EQ(p.role[drop], Role::Water);
    p.position[drop] = Vec<2>(0.7, 0.9);
    writeParticles<2>(dir / "0/particles", p, 0.0, 0);
    std::ostringstream log;
    {
      CaseDirectory c(dir);
      Simulation<2> sim(c, log);
      sim.run();
    }
    for (const char* t : {"0.05", "0.1", "0.15", "0.2"}) {
      const ParticleSet<2> q = readParticles<2>(dir / t / "particles");
      const double time = std::stod(t);
      std::size_t k = 0;
      while (q.id[k] != p.id[drop])
        ++k;
      EXPECT_NEAR(q.velocity[k][1], -spec.g * time, 1e-10) << integrator << " at t = " << t;
      EXPECT_NEAR(q.position[k][1], 0.9 - 0.5 * spec.g * time * time, 1e-10)
          << integrator << " at t = " << t;
    }
    std::filesystem::remove_all(dir);
  }
}

TEST(Simulation, WaterInATankMovingAtConstantVelocityMovesWithIt) {
  // Galilean invariance of the walls: the hydrostatic tank moved at U = 0.5 m/s by a
  // displacement table (its walls) with its water given U, run for 0.2 s beside the same tank
  // at rest. Relative to the tank the two agree to round-off (measured 3e-7 of rho g H in
  // pressure, 1e-8 m/s, 2e-8 dp); bounds 1e-4 of each. The wall's acceleration was once a
  // central difference of its velocity, which across the table's knot at t = 0 read
  // 0.5 m/s / 2e-6 s = 2.5e5 m/s^2 into the first step's wall pressure: 2 % of rho g H,
  // 3 cm/s and 0.08 dp off.
  const test::TankSpec spec = fullTank(0.2);
  const double U = 0.5;
  const auto restDir = test::writeTankCase("tankAtRest", spec);
  const auto movingDir = test::writeTankCase("tankMoving", spec);
  moveTheTank(movingDir, "0 0 0\n1 0.5 0\n", "");
  {
    ParticleSet<2> p = readParticles<2>(movingDir / "0/particles");
    for (std::size_t i = 0; i < p.owned; ++i)
      if (p.role[i] == Role::Water) p.velocity[i] = Vec<2>(U, 0);
    writeParticles<2>(movingDir / "0/particles", p, 0.0, 0);
  }
  expectSameInTheTankFrame("moving tank", restDir, movingDir, "0.2", Vec<2>(U * spec.endTime, 0),
                           Vec<2>(U, 0), spec.rho0 * spec.g * spec.waterHeight, spec.dp);
}

TEST(Simulation, AnAcceleratingTankIsATankUnderStrongerGravity) {
  // The equivalence principle for the walls: a tank accelerated upwards at a = 5 m/s^2 (a
  // velocity table) from rest, with its water, against the same tank at rest under gravity
  // g + a. Relative to the tank both runs are the same equations (Adami's wall pressure takes
  // g - a_w), so with the same steps (maxDeltaT below the CFL step: the CFL step sees the
  // tank's speed) they agree after 0.15 s of the pressure waves the start sends: measured
  // 4e-7 of rho (g + a) H, 8e-8 m/s, 2e-7 dp (2e-5 before the walls' accelerations followed
  // the cell sort); bounds 1e-4. Without density diffusion: its hydrostatic part takes g
  // (Fourtakas et al. 2019), not g - a_w, and with delta 0.1 the accelerating tank's water
  // drifts by 0.9 % of rho (g + a) H from the heavier tank's in 0.3 s.
  test::TankSpec spec = fullTank(0.15);
  spec.extraControl = "domain { min (-1 -1); max (2 2); }\nmaxDeltaT 1e-4;\n";
  spec.delta = 0.0;
  const double a = 5.0, t = spec.endTime;
  const auto restDir = test::writeTankCase("tankHeavier", spec);
  test::writeText(restDir / "constant/g", "g (0 " + std::to_string(-(spec.g + a)) + ");\n");
  const auto movingDir = test::writeTankCase("tankAccelerating", spec);
  moveTheTank(movingDir, "0 0 0\n10 0 50\n", "quantity velocity;"); // v_y = a t
  expectSameInTheTankFrame("accelerating tank", restDir, movingDir, "0.15",
                           Vec<2>(0, 0.5 * a * t * t), Vec<2>(0, a * t),
                           spec.rho0 * (spec.g + a) * spec.waterHeight, spec.dp);
}

TEST(Simulation, ImpulsivelyStartedNoSlipFloorDragsTheWaterAsStokesFirstProblem) {
  // Stokes' first problem: a no-slip floor started at U = 0.1 m/s under water at rest (nu =
  // 4e-3 m^2/s, no gravity, no artificial viscosity), u(y, t) = U erfc(y / (2 sqrt(nu t))).
  // The floor is a belt longer than the tank, sliding under its fixed side walls; the profile
  // is read in the tank's middle fifth at t = 0.3 s, where the boundary layer (2 sqrt(nu t) =
  // 0.07 m, 7 dp) has not yet felt the side walls. It checks the laminar viscosity (Lo & Shao
  // 2002) and the moving no-slip wall's ghost velocity (Adami 2012) together. Measured: the
  // rows' mean u within 1.3 % of U of the solution (the layer slightly thin); bound 3 %.
  const double dp = 0.01, L = 1.0, H = 0.2, U = 0.1, nu = 4e-3, T = 0.3;
  ParticleSet<2> p;
  p.materialNames = {"water", "wall:floor", "wall:tank"};
  const int nx = static_cast<int>(L / dp), ny = static_cast<int>(H / dp);
  test::addBlock<2>(p, 0, Role::Water, {0, 0}, {1, 0}, {0, 1}, nx, ny, dp, 1000);
  const double belt = U * T + 4 * dp; // the floor reaches past each side wall by this
  test::addBlock<2>(p, 1, Role::Wall, {-belt, -3 * dp}, {1, 0}, {0, 1},
                    static_cast<int>((L + 2 * belt) / dp), 3, dp, 1000);
  test::addBlock<2>(p, 2, Role::Wall, {-3 * dp, 0}, {1, 0}, {0, 1}, 3, ny + 5, dp, 1000);
  test::addBlock<2>(p, 2, Role::Wall, {L, 0}, {1, 0}, {0, 1}, 3, ny + 5, dp, 1000);
  const auto dir = test::freshFolder("stokes");
  test::writeText(dir / "system/controlDict",
                  "endTime 0.3;\nwriteInterval 0.3;\nlogInterval 1000;\n");
  test::writeText(dir / "constant/g", "g (0 0);\n");
  test::writeText(dir / "constant/materials",
                  "water { type water; rho0 1000; c0 10; viscosity { alpha 0; nu 4e-3; } "
                  "densityDiffusion { delta 0.1; } }\n");
  test::writeText(dir / "constant/belt.dat", "0 0.1 0\n");
  test::writeText(dir / "constant/wallPatches",
                  "floor { slip noSlip; motion { type table; file \"constant/belt.dat\"; "
                  "quantity velocity; } }\ntank { slip noSlip; }\n");
  writeParticles<2>(dir / "0/particles", p, 0.0, 0);
  std::ostringstream log;
  {
    CaseDirectory c(dir);
    Simulation<2> sim(c, log);
    sim.run();
  }
  const ParticleSet<2> q = readParticles<2>(dir / "0.3/particles");
  // Mean u of the middle fifth per row against the solution at the row's mean height.
  std::vector<double> sumU(ny, 0), sumY(ny, 0);
  std::vector<int> count(ny, 0);
  for (std::size_t i = 0; i < q.owned; ++i) {
    if (q.role[i] != Role::Water || std::abs(q.position[i][0] - 0.5 * L) > 0.1 * L) continue;
    const int row = std::clamp(static_cast<int>(q.position[i][1] / dp), 0, ny - 1);
    sumU[row] += q.velocity[i][0];
    sumY[row] += q.position[i][1];
    ++count[row];
  }
  double worst = 0;
  std::ostringstream profile;
  for (int row = 0; row < ny; ++row) {
    if (count[row] == 0) continue;
    const double y = sumY[row] / count[row], u = sumU[row] / count[row];
    const double exact = U * std::erfc(y / (2 * std::sqrt(nu * T)));
    worst = std::max(worst, std::abs(u - exact));
    profile << y << " " << u << " " << exact << "\n";
  }
  std::printf("Stokes' first problem: largest error %.3e of U\n", worst / U);
  EXPECT_LT(worst, 0.03 * U) << profile.str() << log.str();
  std::filesystem::remove_all(dir);
}

TEST(Simulation, PairForcesConserveMomentum) {
  // A water block and a cohesive soil block side by side, no walls, no gravity, random
  // velocities of 1 m/s: every pair term (pressure, the soil's stress, artificial viscosity
  // and stress, the water-soil pair) is equal and opposite, and both integrators move the
  // momentum by dt times the forces, so the total stays at its start to round-off (measured
  // 7e-17 of sum m|v|; a 1 % asymmetry in the water-soil pair gives 1.6e-4). Bound 1e-12.
  for (const char* integrator : {"symplectic", "leapfrog"}) {
    const double dp = 0.02;
    ParticleSet<2> p;
    p.materialNames = {"water", "sand"};
    test::addBlock<2>(p, 0, Role::Water, {0, 0}, {1, 0}, {0, 1}, 10, 10, dp, 1000);
    test::addBlock<2>(p, 1, Role::Soil, {0.2, 0}, {1, 0}, {0, 1}, 10, 10, dp, 2000);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < p.size(); ++i)
      p.velocity[i] = Vec<2>(u(random), u(random));
    const auto dir = test::freshFolder("momentum");
    test::writeText(dir / "system/controlDict",
                    std::string("endTime 0.02;\nwriteInterval 0.02;\nlogInterval 1000;\n") +
                        "integrator " + integrator + ";\n");
    test::writeText(dir / "constant/g", "g (0 0);\n");
    test::writeText(dir / "constant/materials",
                    "water { type water; rho0 1000; c0 20; viscosity { alpha 0.1; } "
                    "densityDiffusion { delta 0.1; } }\n"
                    "sand { type druckerPrager; rho 2000; E 1e6; nu 0.3; c 2000; phi 30; psi 0; "
                    "artificialStress { epsilon 0.5; n 2.55; } }\n");
    writeParticles<2>(dir / "0/particles", p, 0.0, 0);
    const auto momentum = [](const ParticleSet<2>& q) {
      Vec<2> m = Vec<2>::Zero();
      for (std::size_t i = 0; i < q.owned; ++i)
        m += q.mass[i] * q.velocity[i];
      return m;
    };
    const Vec<2> m0 = momentum(p);
    std::ostringstream log;
    CaseDirectory c(dir);
    Simulation<2> sim(c, log);
    sim.run();
    const Vec<2> m1 = momentum(sim.particles());
    double scale = 0; // sum of |m v|: the size of round-off
    for (std::size_t i = 0; i < p.size(); ++i)
      scale += p.mass[i] * p.velocity[i].norm();
    std::printf("momentum %s: %.3e of %.3e\n", integrator, (m1 - m0).norm(), scale);
    EXPECT_LT((m1 - m0).norm(), 1e-12 * scale) << integrator << "\n" << log.str();
    std::filesystem::remove_all(dir);
  }
}

TEST(Simulation, RunThatWritesNothingLeavesTheCaseAlone) {
  // sphBenchmark and sphSafetyFactor's trials: no time directory and no probe output, even
  // with in-run functions, so a finished run's series stay as they were.
  test::TankSpec spec;
  spec.waterWidth = spec.waterHeight = 0.2;
  spec.width = spec.height = 0.4;
  spec.dp = 0.025;
  spec.endTime = 0.02;
  spec.writeInterval = 0.01;
  spec.extraControl = "functions { front { type surfaceFront; phase water; direction (1 0); "
                      "interval 0.005; plot yes; } }\n";
  const auto dir = test::writeTankCase("writesNothing", spec);
  std::set<std::filesystem::path> before;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    before.insert(e.path());
  SolveOptions o;
  o.writeResults = false;
  o.functions = probeFunctions();
  std::ostringstream log;
  Simulation<2> sim(CaseDirectory(dir), log, o);
  sim.run();
  EXPECT_GT(sim.stepsDone(), 0);
  std::set<std::filesystem::path> after;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    after.insert(e.path());
  EXPECT_EQ(after, before);
  std::filesystem::remove_all(dir);
}

TEST(Simulation, FunctionsNeedTheFactoryTheCallerGives) {
  // The solver knows no function type (it links without the probes): a case with functions
  // run without a factory names the function; with the probes' factory it runs them.
  test::TankSpec spec;
  spec.waterWidth = spec.waterHeight = 0.1;
  spec.width = spec.height = 0.2;
  spec.dp = 0.025;
  spec.extraControl = "functions { front { type surfaceFront; phase water; direction (1 0); } }\n";
  const auto dir = test::writeTankCase("functionsFactory", spec);
  std::ostringstream log;
  const std::string msg = test::inputErrorOf([&] { Simulation<2> sim(CaseDirectory(dir), log); });
  EXPECT_NE(msg.find("controlDict"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'front'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("runs no in-run functions"), std::string::npos) << msg;
  SolveOptions o;
  o.functions = probeFunctions();
  o.maxSteps = 0;
  o.writeResults = false;
  Simulation<2> sim(CaseDirectory(dir), log, o);
  sim.run();
  EXPECT_NE(log.str().find("  function front\n"), std::string::npos) << log.str();
  std::filesystem::remove_all(dir);
}

TEST(Simulation, UnstableRunStopsNamingParticleAndKeepsLastGoodState) {
  test::TankSpec spec;
  spec.dp = 0.05;
  spec.width = 0.5;
  spec.waterWidth = 0.5;
  spec.waterHeight = 0.3;
  spec.endTime = 1.0;
  spec.writeInterval = 1.0;
  // A tiny domain: the column's top rows lie outside it from the start.
  spec.extraControl = "domain { min (-0.5 -0.5); max (1 0.2); }";
  const auto dir = test::writeTankCase("escape", spec);
  CaseDirectory c(dir);
  std::ostringstream log;
  try {
    Simulation<2> sim(c, log);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outside the domain"), std::string::npos) << e.what();
  }
  // Water released above a short domain falls out of its bottom.
  spec.extraControl = "domain { min (-0.5 -0.2); max (1 0.5); }\nmaxDeltaT 1e-3;";
  spec.layers = 0;
  const auto dir2 = test::writeTankCase("escape2", spec);
  CaseDirectory c2(dir2);
  Simulation<2> sim(c2, log);
  try {
    sim.run();
    FAIL() << "expected a run error";
  } catch (const RunError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("particle id"), std::string::npos) << msg;
    EXPECT_NE(msg.find("left the domain"), std::string::npos) << msg;
    EXPECT_NE(msg.find("last good state"), std::string::npos) << msg;
  }
  const auto last = c2.latestTime();
  ASSERT_TRUE(last.has_value());
  EXPECT_GT(last->value, 0.0);
  const ParticleSet<2> p = readParticles<2>(last->path / "particles");
  for (std::size_t i = 0; i < p.owned; ++i)
    EXPECT_GT(p.position[i][1], -0.2);
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(dir2);
}

} // namespace
} // namespace sph
