// lib/time/Integrator.hpp: the soil's density stays within its packing range
// (the soil model's densityRange, share/docs/materials.md) while water's does not; the
// soil's yield acts on the effective stress of the water's pressure at it, or on the total
// stress floored at that pressure.
#include "time/Integrator.hpp"

#include <bit>
#include <cstdint>
#include <gtest/gtest.h>
#include <random>
#include <vector>

namespace sph {
namespace {

struct TwoParticles {
  ParticleSet<2> p;
  IntegratorState<2> s;
  PhaseTable phases;

  TwoParticles() {
    p.resize(2);
    p.owned = 2;
    p.role = {Role::Soil, Role::Water};
    p.material = {0, 1};
    p.density = {2000.0, 1000.0};
    PhaseConstants soil;
    soil.role = Role::Soil;
    soil.rho0 = 2000.0;
    soil.soil = DruckerPragerBui2008{}.coefficients();
    soil.soilDensityMin = 0.98 * 2000.0;
    soil.soilDensityMax = 1.02 * 2000.0;
    PhaseConstants water;
    water.rho0 = 1000.0;
    water.eos = TaitEOS(1000.0, 10.0, 7.0);
    phases = {soil, water};
    s.soilList.build(p.role, p.owned);
    s.resize(2, true);
  }
};

TEST(Integrator, SoilDensityStaysInItsRangeWaterDoesNot) {
  for (double rate : {-1e6, 1e6}) {
    TwoParticles t;
    t.s.densityRate = {rate, rate};
    symplecticPredict(t.p, t.s, t.phases, 1e-3); // +- 500 kg/m^3 over the half step
    EXPECT_DOUBLE_EQ(t.p.density[0], rate < 0 ? 1960.0 : 2040.0);
    EXPECT_DOUBLE_EQ(t.p.density[1], 1000.0 + 0.5e-3 * rate);
    leapfrogKickDrift(t.p, t.s, t.phases, 1e-3);
    EXPECT_DOUBLE_EQ(t.p.density[0], rate < 0 ? 1960.0 : 2040.0);
  }
}

TEST(Integrator, SoilDensityInsideItsRangeFollowsTheContinuityRate) {
  TwoParticles t;
  t.s.densityRate = {1e4, 0.0};
  leapfrogKickDrift(t.p, t.s, t.phases, 1e-3);
  EXPECT_DOUBLE_EQ(t.p.density[0], 2010.0);
}

// A cohesionless soil particle (phi 30) under water of pressure p~ = 10 kPa, at rest: total
// stress -p~ I plus a deviatoric shear q. Its effective stress sigma + p~ I is the shear
// alone, outside the cone of any friction angle; the total stress -p~ I + q is inside it
// for q below alpha_phi 3 p~.
SymTensor soilUnderWaterAfterAStep(PoreStress stress, double pore, double shear) {
  TwoParticles t; // DruckerPragerBui2008{}: c = 0, phi 30
  t.phases[0].poreStress = stress;
  t.p.stress[0] = SymTensor{{-1e4, -1e4, -1e4, shear, 0, 0}};
  t.s.waterAtSoil.pressure[0] = pore;
  symplecticPredict(t.p, t.s, t.phases, 1e-6); // no strain rate: only the return mapping
  return t.p.stress[0];
}

TEST(Integrator, SoilYieldsOnTheEffectiveStress) {
  const double pore = 1e4, shear = 1e3; // sqrt(J2) = 1 kPa < alpha_phi I1 = 0.16 * 30 kPa
  // Effective: the shear has nothing to stand on and is returned to the apex, sigma' = 0.
  const SymTensor effective = soilUnderWaterAfterAStep(PoreStress::Effective, pore, shear);
  EXPECT_NEAR(effective[SymTensor::XY], 0.0, 1e-9);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(effective[k], -pore, 1e-9); // total = sigma' - p~ I
  // Total stress: the water's pressure confines the shear, which stays.
  const SymTensor total = soilUnderWaterAfterAStep(PoreStress::Total, pore, shear);
  EXPECT_DOUBLE_EQ(total[SymTensor::XY], shear);
}

// updateSoilList takes the soil four (or two) at a time where their materials agree: each soil
// particle must end with the bits updateSoil alone gives it, for runs of one material, mixed
// runs and a tail shorter than four, two models (effective and total stress) and water between.
TEST(Integrator, SoilListUpdatesEachParticleAsUpdateSoilDoes) {
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  // 0: water; 1, 2: the soils, in the soil list's order 1111 1211 2222 1122 12 1
  const std::vector<std::uint16_t> material = {1, 1, 0, 1, 1, 1, 2, 1, 1, 0, 2, 2,
                                               2, 2, 1, 1, 0, 2, 2, 1, 2, 0, 1};
  const std::size_t n = material.size();
  ParticleSet<2> p;
  p.resize(n);
  p.owned = n;
  p.material = material;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    p.role[i] = material[i] == 0 ? Role::Water : Role::Soil;
    p.density[i] = material[i] == 0 ? 1000.0 : 2000.0 * (1.0 + 0.03 * u(rng));
    const double mean = -2e4 * (1.0 + 0.5 * u(rng));
    p.stress[i] = SymTensor{
        {mean + 2e4 * u(rng), mean + 2e4 * u(rng), mean + 2e4 * u(rng), 2e4 * u(rng), 0.0, 0.0}};
    p.plasticStrain[i] = 1e-3 * (1.0 + u(rng));
  }
  PhaseTable phases(3);
  phases[0].rho0 = 1000.0;
  phases[0].eos = TaitEOS(1000.0, 10.0, 7.0);
  for (int m = 1; m <= 2; ++m) {
    DruckerPragerBui2008 model;
    model.c = m == 1 ? 5e3 : 0.0;
    model.phi = m == 1 ? 30.0 : 35.0;
    model.psi = m == 1 ? 5.0 : 0.0;
    phases[m].role = Role::Soil;
    phases[m].rho0 = 2000.0;
    phases[m].soil = model.coefficients();
    phases[m].soilDensityMin = 0.98 * 2000.0;
    phases[m].soilDensityMax = 1.02 * 2000.0;
    phases[m].poreStress = m == 1 ? PoreStress::Effective : PoreStress::Total;
  }
  IntegratorState<2> s;
  s.soilList.build(p.role, p.owned);
  s.resize(n, true);
  for (std::size_t k = 0; k < s.soilList.size(); ++k) {
    s.stress0[k] = p.stress[s.soilList.particle[k]];
    for (int c = 0; c < 6; ++c)
      s.strainRate[k][c] = c < 4 ? 1e-1 * u(rng) : 0.0;
    s.spin[k] = Spin{1e-1 * u(rng), 0.0, 0.0};
    s.waterAtSoil.pressure[k] = 5e3 * (1.0 + u(rng));
  }
  ASSERT_EQ(s.soilList.size(), 19u);
  const double dt = 1e-3;
  const ParticleSet<2> start = p;
  ParticleSet<2> one = p;
  for (std::size_t k = 0; k < s.soilList.size(); ++k) {
    const std::size_t i = s.soilList.particle[k];
    updateSoil(one, s, phases[one.material[i]], i, s.stress0[k], dt, &one.plasticStrain[i]);
  }
  updateSoilList(p, s, phases, s.stress0, dt, true);
  int plastic = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 6; ++c)
      EXPECT_EQ(bits(p.stress[i][c]), bits(one.stress[i][c])) << "particle " << i << ", " << c;
    EXPECT_EQ(bits(p.pressure[i]), bits(one.pressure[i])) << "particle " << i;
    EXPECT_EQ(bits(p.density[i]), bits(one.density[i])) << "particle " << i;
    EXPECT_EQ(bits(p.plasticStrain[i]), bits(one.plasticStrain[i])) << "particle " << i;
    plastic += one.plasticStrain[i] != start.plasticStrain[i];
  }
  EXPECT_GT(plastic, 3);  // some on the general path
  EXPECT_LT(plastic, 19); // and some not
}

} // namespace
} // namespace sph
