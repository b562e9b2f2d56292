// Drucker-Prager soil of Bui et al. (2008) at one material point, against closed forms.
#include "materials/DruckerPragerBui2008.hpp"
#include "support/SymTensorChecks.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <gtest/gtest.h>
#include <numbers>
#include <random>
#include <vector>

namespace sph {
namespace {

using DP = DruckerPragerBui2008;
constexpr double pi = std::numbers::pi;

using test::diag;
using test::expectTensorNear;
using test::maxAbs;
using test::rotated;

DP soil(double c, double phi, double psi) {
  DP m;
  m.rho = 2000.0;
  m.E = 2e7;
  m.nu = 0.3;
  m.c = c;
  m.phi = phi;
  m.psi = psi;
  return m;
}

/// Stress rate of Hooke's law alone, 2G eps_dev + K tr(eps) I (no spin).
SymTensor hooke(const DP& m, const SymTensor& e) {
  const double G = m.shearModulus(), K = m.bulkModulus();
  SymTensor r = DP::deviator(e);
  for (double& v : r.c)
    v *= 2.0 * G;
  for (int i = 0; i < 3; ++i)
    r[i] += K * e.trace();
  return r;
}

/// A stress on the yield surface f = 0: mean stress p (compression negative) and a deviator
/// of direction d scaled to the cone.
SymTensor onSurface(const DP& m, double mean, SymTensor d) {
  d = DP::deviator(d);
  const double r = (m.kc() - m.alphaPhi() * 3.0 * mean) / std::sqrt(DP::J2(d));
  SymTensor s;
  for (int i = 0; i < 6; ++i)
    s[i] = r * d[i];
  for (int i = 0; i < 3; ++i)
    s[i] += mean;
  return s;
}

// --- constants ---

TEST(DruckerPragerBui2008, PlaneStrainConstantsAt30Degrees) {
  const DP m = soil(1000.0, 30.0, 0.0);
  EXPECT_NEAR(m.alphaPhi(), 0.1601, 5e-5);
  EXPECT_NEAR(m.kc() / m.c, 0.8321, 5e-5);
  // tan 30 = 1/sqrt(3): alpha = 1/sqrt(39), k_c = 3c/sqrt(13).
  EXPECT_NEAR(m.alphaPhi(), 1.0 / std::sqrt(39.0), 1e-15);
  EXPECT_NEAR(m.kc(), 3000.0 / std::sqrt(13.0), 1e-10 * m.kc());
  EXPECT_EQ(m.alphaPsi(), 0.0);
  EXPECT_NEAR(m.shearModulus(), 2e7 / 2.6, 1e-6);
  EXPECT_NEAR(m.bulkModulus(), 2e7 / 1.2, 1e-6);
}

TEST(DruckerPragerBui2008, StrengthReductionEq14) {
  DP m = soil(10e3, 20.0, 9.0); // Table 1, test 1, with SRF = 1.4
  m.SRF = 1.4;
  const double t = std::tan(20.0 * pi / 180.0) / 1.4; // tan phi_r
  EXPECT_NEAR(m.reducedCohesion(), 10e3 / 1.4, 1e-9);
  EXPECT_NEAR(std::tan(m.reducedPhiRad()), t, 1e-14);
  EXPECT_NEAR(m.alphaPhi(), t / std::sqrt(9.0 + 12.0 * t * t), 1e-14);
  EXPECT_NEAR(m.kc(), 3.0 * 10e3 / 1.4 / std::sqrt(9.0 + 12.0 * t * t), 1e-10 * m.kc());
  // psi = 9 < phi_r = 14.6 degrees: the dilatancy angle is kept.
  EXPECT_NEAR(m.alphaPsi(), DP::planeStrainAlpha(9.0 * pi / 180.0), 1e-15);
  // psi > phi_r: psi_r = phi_r.
  DP n = soil(0.0, 30.0, 30.0);
  n.SRF = 2.0;
  EXPECT_DOUBLE_EQ(n.alphaPsi(), n.alphaPhi());
}

TEST(DruckerPragerBui2008, ConeMatchOptions) {
  DP m = soil(1000.0, 30.0, 30.0); // sin 30 = 1/2
  m.coneMatch = ConeMatch::Outer;
  EXPECT_NEAR(m.alphaPhi(), 1.0 / (std::sqrt(3.0) * 2.5), 1e-15);
  EXPECT_NEAR(m.kc(), 1000.0 * 3.0 / 2.5, 1e-10);
  EXPECT_DOUBLE_EQ(m.alphaPsi(), m.alphaPhi());
  m.coneMatch = ConeMatch::Inner;
  EXPECT_NEAR(m.alphaPhi(), 1.0 / (std::sqrt(3.0) * 3.5), 1e-15);
  EXPECT_NEAR(m.kc(), 1000.0 * 3.0 / 3.5, 1e-10);
  // The plane-strain cone lies inside both.
  const DP p = soil(1000.0, 30.0, 30.0);
  EXPECT_LT(p.alphaPhi(), m.alphaPhi());
  EXPECT_LT(p.kc(), m.kc());
}

TEST(DruckerPragerBui2008, Invariants) {
  const SymTensor s{{-3.0, 1.0, 5.0, 2.0, -1.0, 0.5}};
  EXPECT_DOUBLE_EQ(DP::I1(s), 3.0);
  const SymTensor d = DP::deviator(s);
  expectTensorNear(d, SymTensor{{-4.0, 0.0, 4.0, 2.0, -1.0, 0.5}}, 1e-15);
  // J2 = s:s/2 = (16 + 16 + 2 (4 + 1 + 0.25)) / 2
  EXPECT_NEAR(DP::J2(s), 21.25, 1e-13);
  const DP m = soil(100.0, 30.0, 0.0);
  EXPECT_NEAR(m.yieldFunction(s), std::sqrt(21.25) + m.alphaPhi() * 3.0 - m.kc(), 1e-13);
}

// --- elastic response (eq. 9 with lambda_dot = 0) ---

TEST(DruckerPragerBui2008, UniaxialStrainIsPlaneStrainHooke) {
  const DP m = soil(0.0, 30.0, 0.0);
  const double K = m.bulkModulus(), G = m.shearModulus(), e = 1e-3;
  const SymTensor sigma = diag(-1e5, -1e5, -1e5); // well inside the cone
  double ld = -1.0;
  const SymTensor r = m.stressRate(sigma, diag(e, 0, 0), Spin{}, &ld);
  EXPECT_EQ(ld, 0.0);
  expectTensorNear(r, diag((K + 4 * G / 3) * e, (K - 2 * G / 3) * e, (K - 2 * G / 3) * e), 1e-12);
  // sigma_zz evolves although eps_dot_zz = 0 (plane strain).
  EXPECT_GT(std::abs(r[SymTensor::ZZ]), 0.0);
}

TEST(DruckerPragerBui2008, PureShearGivesOnlyShearStress) {
  const DP m = soil(0.0, 30.0, 0.0);
  const double e = 1e-3;
  const SymTensor r = m.stressRate(diag(-1e5, -1e5, -1e5), SymTensor{{0, 0, 0, e, 0, 0}}, Spin{});
  EXPECT_NEAR(r[SymTensor::XY], 2.0 * m.shearModulus() * e, 1e-12 * m.shearModulus() * e);
  for (int i : {0, 1, 2, 4, 5})
    EXPECT_EQ(r[i], 0.0) << i;
}

// --- plastic flow (eqs. 7-9) ---

TEST(DruckerPragerBui2008, PlasticRateIsTangentToTheCone) {
  // On the surface and loading: eq. 8 makes df = df/dsigma : dsigma vanish.
  for (double psi : {0.0, 10.0}) {
    const DP m = soil(5e3, 30.0, psi);
    const SymTensor sigma = onSurface(m, -5e4, SymTensor{{1.0, -0.5, 0.2, 0.7, 0.1, -0.3}});
    EXPECT_NEAR(m.yieldFunction(sigma), 0.0, 1e-10 * m.kc());
    // loading: shearing along s, with some compression and an off-axis part
    SymTensor eps = DP::deviator(sigma);
    for (double& v : eps.c)
      v *= 1e-3 / std::sqrt(DP::J2(sigma));
    eps[SymTensor::XX] += -2e-4;
    eps[SymTensor::YZ] += 3e-4;
    double ld = 0.0;
    const SymTensor r = m.stressRate(sigma, eps, Spin{0.3, -0.2, 0.1}, &ld);
    EXPECT_GT(ld, 0.0);
    const double sqrtJ2 = std::sqrt(DP::J2(sigma));
    SymTensor dfds = DP::deviator(sigma);
    for (double& v : dfds.c)
      v /= 2.0 * sqrtJ2;
    for (int i = 0; i < 3; ++i)
      dfds[i] += m.alphaPhi();
    EXPECT_NEAR(DP::contract(dfds, r), 0.0, 1e-12 * maxAbs(r));
    // eq. 8 written out
    const double K = m.bulkModulus(), G = m.shearModulus();
    const double expected =
        (3 * m.alphaPhi() * K * eps.trace() + G / sqrtJ2 * DP::contract(DP::deviator(sigma), eps)) /
        (9 * m.alphaPhi() * m.alphaPsi() * K + G);
    EXPECT_NEAR(ld, expected, 1e-12 * expected);
  }
}

TEST(DruckerPragerBui2008, NonAssociatedFlowWithZeroDilatancyIsIsochoric) {
  for (double psi : {0.0, 10.0}) {
    const DP m = soil(5e3, 30.0, psi);
    const SymTensor sigma = onSurface(m, -5e4, SymTensor{{1.0, -0.5, 0.2, 0.7, 0, 0}});
    // compressive and shearing along s: loading
    const SymTensor eps{{5e-4, -1e-3, -3e-4, 7e-4, 0.0, 0.0}};
    double ld = 0.0;
    const SymTensor r = m.stressRate(sigma, eps, Spin{}, &ld);
    ASSERT_GT(ld, 0.0);
    // the plastic correction lambda_dot [3 alpha_psi K I + (G/sqrt J2) s]
    const SymTensor h = hooke(m, eps);
    SymTensor corr;
    for (int i = 0; i < 6; ++i)
      corr[i] = h[i] - r[i];
    EXPECT_NEAR(corr.trace(), 9.0 * m.alphaPsi() * m.bulkModulus() * ld, 1e-10 * maxAbs(corr));
    if (psi == 0.0) {
      EXPECT_NEAR(corr.trace(), 0.0, 1e-12 * maxAbs(corr));
    }
    // and the deviatoric part is along s
    const SymTensor s = DP::deviator(sigma), dc = DP::deviator(corr);
    const double scale = ld * m.shearModulus() / std::sqrt(DP::J2(sigma));
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(dc[i], scale * s[i], 1e-10 * maxAbs(corr));
  }
}

TEST(DruckerPragerBui2008, UnloadingFromTheSurfaceIsElastic) {
  const DP m = soil(5e3, 30.0, 10.0);
  const SymTensor sigma = onSurface(m, -5e4, SymTensor{{0, 0, 0, 1.0, 0, 0}});
  const SymTensor eps{{0, 0, 0, -1e-3, 0, 0}}; // shear reversal
  double ld = -1.0;
  const SymTensor r = m.stressRate(sigma, eps, Spin{}, &ld);
  EXPECT_EQ(ld, 0.0);
  expectTensorNear(r, hooke(m, eps), 1e-14);
}

// --- Bui 2008 corrections: stress scaling and tension cracking ---

TEST(DruckerPragerBui2008, ReturnScalesTheDeviatorOntoTheCone) {
  const DP m = soil(5e3, 30.0, 0.0);
  const SymTensor out{{-8e4, -2e4, -5e4, 6e4, 1e4, -2e4}};
  ASSERT_GT(m.yieldFunction(out), 0.0);
  SymTensor s = out;
  m.returnToYieldSurface(s);
  EXPECT_NEAR(m.yieldFunction(s), 0.0, 1e-12 * maxAbs(out));
  EXPECT_NEAR(s.trace(), out.trace(), 1e-12 * maxAbs(out));
  const SymTensor d0 = DP::deviator(out), d1 = DP::deviator(s);
  const double r = std::sqrt(DP::J2(s) / DP::J2(out));
  EXPECT_LT(r, 1.0);
  EXPECT_NEAR(r, (m.kc() - m.alphaPhi() * out.trace()) / std::sqrt(DP::J2(out)), 1e-12);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(d1[i], r * d0[i], 1e-12 * maxAbs(out)) << i;
  // A stress inside the cone is left alone, bit for bit.
  const SymTensor in{{-8e4, -6e4, -7e4, 1e4, 0, 0}};
  ASSERT_LT(m.yieldFunction(in), 0.0);
  SymTensor t = in;
  m.returnToYieldSurface(t);
  EXPECT_EQ(t, in);
}

TEST(DruckerPragerBui2008, TensionCrackingCohesionlessGoesToTheOrigin) {
  const DP m = soil(0.0, 30.0, 0.0);
  for (const SymTensor& tens : {diag(3e4, 3e4, 3e4), SymTensor{{4e4, 1e4, 2e4, 5e3, -2e3, 1e3}}}) {
    SymTensor s = tens;
    m.returnToYieldSurface(s);
    EXPECT_NEAR(s.trace(), 0.0, 1e-12 * maxAbs(tens));
    expectTensorNear(s, SymTensor{}, 0.0, 1e-12 * maxAbs(tens));
  }
}

TEST(DruckerPragerBui2008, TensionCrackingWithCohesionGoesToTheApex) {
  const DP m = soil(2e4, 30.0, 0.0);
  const double apex = m.kc() / m.alphaPhi(); // I1 of the apex, = 3 c sqrt(3) here
  EXPECT_NEAR(apex, 3.0 * 2e4 * std::sqrt(3.0), 1e-9 * apex);
  for (const SymTensor& tens : {diag(1e5, 1e5, 1e5), SymTensor{{2e5, 5e4, 1e5, 2e4, 1e4, -3e4}}}) {
    ASSERT_GT(tens.trace(), apex);
    SymTensor s = tens;
    m.returnToYieldSurface(s);
    EXPECT_NEAR(s.trace(), apex, 1e-12 * maxAbs(tens));
    expectTensorNear(DP::deviator(s), SymTensor{}, 0.0, 1e-12 * maxAbs(tens));
    EXPECT_NEAR(m.yieldFunction(s), 0.0, 1e-10 * m.kc());
  }
  // Tensile but below the apex and inside the cone: unchanged.
  const SymTensor below = diag(0.2 * apex, 0.1 * apex, 0.1 * apex);
  ASSERT_LT(m.yieldFunction(below), 0.0);
  SymTensor s = below;
  m.returnToYieldSurface(s);
  EXPECT_EQ(s, below);
}

TEST(DruckerPragerBui2008, FrictionlessCohesiveHasNoApex) {
  // phi = 0, c > 0: a von Mises-like cylinder, alpha_phi = 0 divides nothing.
  const DP m = soil(1e4, 0.0, 0.0);
  ASSERT_EQ(m.alphaPhi(), 0.0);
  const SymTensor tens{{5e5, 1e5, 2e5, 3e5, 0, 0}};
  SymTensor s = tens;
  m.returnToYieldSurface(s);
  for (double v : s.c)
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_NEAR(s.trace(), tens.trace(), 1e-12 * maxAbs(tens));
  EXPECT_NEAR(std::sqrt(DP::J2(s)), m.kc(), 1e-10 * m.kc());
  // and c = 0 as well: no shear strength at all
  const DP f = soil(0.0, 0.0, 0.0);
  s = tens;
  f.returnToYieldSurface(s);
  expectTensorNear(s, diag(tens.trace() / 3, tens.trace() / 3, tens.trace() / 3), 1e-12);
  // the rate at a zero deviator (apex of any cone) stays finite
  const SymTensor r =
      m.stressRate(diag(-1e4, -1e4, -1e4), SymTensor{{0, 0, 0, 1e-3, 0, 0}}, Spin{});
  for (double v : r.c)
    EXPECT_TRUE(std::isfinite(v));
}

// --- Jaumann rotation ---

TEST(DruckerPragerBui2008, JaumannTermsAreOmegaSigmaMinusSigmaOmega) {
  const DP m = soil(1e6, 30.0, 0.0); // strong: elastic
  const SymTensor sigma{{-3e4, -1e4, -2e4, 4e3, -2e3, 1e3}};
  const Spin w{0.3, -0.7, 0.2};
  const SymTensor r = m.stressRate(sigma, SymTensor{}, w);
  const Mat3 W = w.matrix(), S = sigma.matrix();
  expectTensorNear(r, SymTensor::fromMatrix(W * S - S * W), 1e-14);
  // invariant rates vanish: tr and s:ds
  EXPECT_NEAR(r.trace(), 0.0, 1e-12 * maxAbs(r));
  EXPECT_NEAR(DP::contract(DP::deviator(sigma), r), 0.0, 1e-12 * maxAbs(r) * maxAbs(sigma));
}

TEST(DruckerPragerBui2008, RigidSpinRotatesTheStressWithTheBody) {
  // v = Omega e_z x r: grad v = [[0, -Omega], [Omega, 0]], omega_xy = -Omega, and the body
  // turns counter-clockwise: after a quarter turn the material x axis points along y.
  const double Omega = 2.0;
  Eigen::Matrix2d gradV;
  gradV << 0.0, -Omega, Omega, 0.0;
  const Spin w = spinFromVelocityGradient<2>(gradV);
  EXPECT_EQ(w, (Spin{-Omega, 0, 0}));
  expectTensorNear(strainRateFromVelocityGradient<2>(gradV), SymTensor{}, 0.0, 0.0);

  const DP m = soil(1e6, 30.0, 0.0);
  const DruckerPragerCoefficients k = m.coefficients();
  const SymTensor sigma0{{-3e4, -1e4, -2e4, 6e3, 0, 0}};
  const double I10 = sigma0.trace(), J20 = DP::J2(sigma0);
  // in-plane deviator z = ((s_xx - s_yy)/2, s_xy): explicit Euler multiplies |z|^2 by
  // 1 + 4 (Omega dt)^2 per step, the rest of J2 is kept exactly.
  const double z2 = 1e4 * 1e4 + 6e3 * 6e3;
  const long N = 12'000'000; // J2 drift pi^2/N = 8e-7
  const double T = 0.5 * pi / Omega, dt = T / N;
  SymTensor s = sigma0;
  double ep = 0.0, maxI1 = 0.0;
  for (long n = 0; n < N; ++n) {
    k.integrate(s, SymTensor{}, w, dt, ep);
    maxI1 = std::max(maxI1, std::abs(s.trace() - I10));
  }
  EXPECT_LT(maxI1, 1e-10 * std::abs(I10));
  const double growth = std::pow(1.0 + 4.0 * Omega * Omega * dt * dt, static_cast<double>(N));
  EXPECT_NEAR(DP::J2(s), J20 + z2 * (growth - 1.0), 1e-9 * J20);
  EXPECT_LT(std::abs(DP::J2(s) - J20), 1e-6 * J20);
  EXPECT_EQ(ep, 0.0);
  // quarter turn: xx <-> yy, xy -> -xy, zz kept
  expectTensorNear(s, SymTensor{{-1e4, -3e4, -2e4, -6e3, 0, 0}}, 1e-6);
}

TEST(DruckerPragerBui2008, RigidSpinIn3DMatchesTheRotatedStress) {
  const Vec3 axis = Vec3(1.0, -2.0, 0.5).normalized();
  const double Omega = 1.5, T = 1.0;
  Mat3 gradV; // v = Omega axis x r
  gradV << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  gradV *= Omega;
  const Spin w = spinFromVelocityGradient<3>(gradV);
  const DP m = soil(1e6, 30.0, 0.0);
  const SymTensor sigma0{{-3e4, -1e4, -2e4, 6e3, -4e3, 2e3}};
  const int N = 100'000;
  SymTensor s = sigma0;
  double ep = 0.0;
  const DruckerPragerCoefficients k = m.coefficients();
  for (int n = 0; n < N; ++n)
    k.integrate(s, SymTensor{}, w, T / N, ep);
  const Mat3 R = Eigen::AngleAxisd(Omega * T, axis).toRotationMatrix();
  expectTensorNear(s, rotated(R, sigma0), 1e-4);
  EXPECT_NEAR(s.trace(), sigma0.trace(), 1e-10 * maxAbs(sigma0));
}

// integrate() takes a short path for a point inside the cone before and after its step: it
// must give the bits of the documented step, sigma + dt stressRate, then the return.
TEST(DruckerPragerBui2008, IntegrateIsTheExplicitStepAndTheReturnToTheBit) {
  const DP m = soil(5e3, 30, 5);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int elastic = 0, plastic = 0;
  for (int k = 0; k < 2000; ++k) {
    const double mean = -2e4 * (1.0 + u(rng));
    SymTensor sigma =
        onSurface(m, mean, SymTensor{{u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)}});
    const double shrink = 0.5 + 0.6 * (0.5 + 0.5 * u(rng)); // inside, on and outside the cone
    for (int i = 0; i < 6; ++i)
      sigma[i] = i < 3 ? mean + shrink * (sigma[i] - mean) : shrink * sigma[i];
    const SymTensor eps{
        {1e-2 * u(rng), 1e-2 * u(rng), 1e-2 * u(rng), 1e-2 * u(rng), 1e-2 * u(rng), 1e-2 * u(rng)}};
    Spin w;
    w.xy = 1e-2 * u(rng);
    w.yz = 1e-2 * u(rng);
    w.xz = 1e-2 * u(rng);
    const double dt = 1e-4;
    SymTensor fast = sigma;
    double eq = 0.0;
    m.integrate(fast, eps, w, dt, eq);
    double lambdaDot = 0.0;
    const SymTensor rate = m.stressRate(sigma, eps, w, &lambdaDot);
    SymTensor step;
    for (int i = 0; i < 6; ++i)
      step[i] = sigma[i] + dt * rate[i];
    const SymTensor beforeReturn = step;
    m.returnToYieldSurface(step);
    for (int i = 0; i < 6; ++i)
      EXPECT_EQ(fast[i], step[i]) << "point " << k << ", component " << i;
    const bool wasElastic = lambdaDot == 0.0 && step == beforeReturn;
    EXPECT_EQ(eq == 0.0, wasElastic) << "point " << k;
    (wasElastic ? elastic : plastic)++;
  }
  EXPECT_GT(elastic, 200);
  EXPECT_GT(plastic, 200);
}

// integrateTogether() updates four or two points at once (one per SSE2 lane on the general
// path): each must get the bits, its sign of zero included, of integrate() on its own, whichever
// paths they take (inside the cone, on it, outside, at and beyond the apex, loading and
// unloading), for a cohesive cone, a cohesionless one (apex at I1 = 0) and phi = 0 (no apex).
TEST(DruckerPragerBui2008, IntegrateTogetherIsOneIntegrateEachToTheBit) {
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  struct Point {
    SymTensor sigma, eps;
    Spin w;
    double plasticStrain;
  };
  const auto expectSame = [&](const Point& got, const Point& want, std::size_t n, int width) {
    for (int i = 0; i < 6; ++i)
      EXPECT_EQ(bits(got.sigma[i]), bits(want.sigma[i]))
          << "point " << n << " of " << width << ", component " << i;
    EXPECT_EQ(bits(got.plasticStrain), bits(want.plasticStrain))
        << "point " << n << " of " << width;
  };
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int groups = 0, plasticGroups = 0;
  for (const DP& m : {soil(5e3, 30, 5), soil(0.0, 35, 10), soil(1e4, 0, 0)}) {
    const DruckerPragerCoefficients k = m.coefficients();
    const double apexMean = k.alphaPhi > 0.0 ? k.apexI1 / 3.0 : 1e4;
    std::vector<Point> points;
    for (int n = 0; n < 1200; ++n) {
      Point q;
      const double mean = -2e4 * (1.0 + u(rng));
      q.sigma = onSurface(m, mean, SymTensor{{u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)}});
      // inside, on and outside the cone, most near it (the general path)
      const double shrink = 0.7 + 0.5 * (0.5 + 0.5 * u(rng));
      for (int i = 0; i < 6; ++i)
        q.sigma[i] = i < 3 ? mean + shrink * (q.sigma[i] - mean) : shrink * q.sigma[i];
      if (n % 10 == 0) q.sigma = diag(apexMean, apexMean, apexMean); // at the apex
      if (n % 10 == 1) q.sigma = diag(apexMean + 50.0, apexMean + 50.0, apexMean + 50.0);
      for (int i = 0; i < 6; ++i)
        q.eps[i] = 1e-2 * u(rng);
      if (n % 10 == 2) q.eps = SymTensor{{0.5, 0.5, 0.5, 0.0, 0.0, 0.0}}; // towards tension
      q.w = Spin{1e-2 * u(rng), 1e-2 * u(rng), 1e-2 * u(rng)};
      q.plasticStrain = n % 3 == 0 ? 0.0 : n % 3 == 1 ? -0.0 : 1e-3 * (1.0 + u(rng));
      points.push_back(q);
    }
    std::shuffle(points.begin(), points.end(), rng);
    const double dt = 1e-4;
    for (std::size_t n = 0; n + 4 <= points.size(); n += 4) {
      Point one[4], four[4], two[4];
      StressPoint fourAt[4], twoAt[4];
      int plastic = 0;
      for (int l = 0; l < 4; ++l) {
        one[l] = four[l] = two[l] = points[n + l];
        k.integrate(one[l].sigma, one[l].eps, one[l].w, dt, one[l].plasticStrain);
        plastic += one[l].plasticStrain != points[n + l].plasticStrain;
        fourAt[l] = StressPoint{&four[l].sigma, &four[l].eps, &four[l].w, &four[l].plasticStrain};
        twoAt[l] = StressPoint{&two[l].sigma, &two[l].eps, &two[l].w, &two[l].plasticStrain};
      }
      k.integrateTogether<4>(fourAt, dt);
      k.integrateTogether<2>({twoAt[0], twoAt[1]}, dt);
      k.integrateTogether<2>({twoAt[2], twoAt[3]}, dt);
      for (int l = 0; l < 4; ++l) {
        expectSame(four[l], one[l], n + l, 4);
        expectSame(two[l], one[l], n + l, 2);
      }
      ++groups;
      plasticGroups += plastic == 4;
    }
  }
  EXPECT_EQ(groups, 900);
  EXPECT_GT(plasticGroups, 20); // all four points of a group on the general path, plastic
}

} // namespace
} // namespace sph
