// Stress update of one Drucker-Prager material point, Bui, Fukagawa, Sako & Ohno (2008),
// paper eqs. 3-9 (share/docs/materials.md, "Equations implemented"). Compression negative; 3x3
// stress even in 2D (plane strain).
#include "materials/DruckerPragerBui2008.hpp"

#include "core/Inline.hpp"
#include "io/Dictionary.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace sph {

namespace {

using DP = DruckerPragerBui2008;

/// Jaumann terms of eq. 9, sigma^ag omega^bg + sigma^gb omega^ag = (omega sigma - sigma
/// omega)^ab with omega_ab = (dv_a/dx_b - dv_b/dx_a)/2: a rigidly spinning point
/// (grad v = omega) has sigma(t) = R sigma0 R^T, R = exp(omega t), whose rate this is.
/// With A = omega sigma, sigma omega = -A^T, so the term is A + A^T.
SPH_ALWAYS_INLINE inline SymTensor jaumann(const SymTensor& s, const Spin& w) {
  const double sxx = s[SymTensor::XX], syy = s[SymTensor::YY], szz = s[SymTensor::ZZ];
  const double sxy = s[SymTensor::XY], syz = s[SymTensor::YZ], sxz = s[SymTensor::XZ];
  SymTensor r;
  r[SymTensor::XX] = 2.0 * (w.xy * sxy + w.xz * sxz);
  r[SymTensor::YY] = 2.0 * (-w.xy * sxy + w.yz * syz);
  r[SymTensor::ZZ] = -2.0 * (w.xz * sxz + w.yz * syz);
  r[SymTensor::XY] = w.xy * (syy - sxx) + w.xz * syz + w.yz * sxz;
  r[SymTensor::YZ] = w.yz * (szz - syy) - w.xy * sxz - w.xz * sxy;
  r[SymTensor::XZ] = w.xz * (szz - sxx) + w.xy * syz - w.yz * sxy;
  return r;
}

/// Well inside the cone, f < -tol scale, i.e. sqrt(J2) (1 + tol) < k_c - alpha_phi I1 - tol
/// (k_c + |alpha_phi I1|): decided on J2 without the square root (most points, most steps).
SPH_ALWAYS_INLINE inline bool wellInsideCone(const DruckerPragerCoefficients& k, double I1,
                                             double J2) {
  const double tol = DruckerPragerCoefficients::onSurfaceTol;
  const double inside = k.kc - k.alphaPhi * I1 - tol * (k.kc + std::abs(k.alphaPhi * I1));
  return inside > 0.0 && J2 * (1.0 + tol) * (1.0 + tol) < inside * inside;
}

/// The cone's radius sqrt(J2) at mean stress `mean` (0 beyond the apex).
SPH_ALWAYS_INLINE inline double coneLimit(const DruckerPragerCoefficients& k, double mean) {
  return std::max(0.0, k.kc - k.alphaPhi * 3.0 * mean);
}

/// What eq. 8 and the plastic term of eq. 9 need of sigma.
struct PlasticState {
  SymTensor s;          // deviator
  double sqrtJ2 = 0.0;  // sqrt(s:s/2)
  double lambdaDot = 0; // eq. 8, 0 when elastic or unloading
};

/// The invariants of sigma that the update reads first: its deviator, J2 and I1.
struct Invariants {
  SymTensor s;
  double J2, I1;
  explicit Invariants(const SymTensor& sigma)
      : s(DP::deviator(sigma)), J2(0.5 * DP::contract(s, s)), I1(sigma.trace()) {}
};

/// plasticState with sigma's invariants given, known not to lie well inside the cone.
SPH_ALWAYS_INLINE inline PlasticState plasticStateNearCone(const DruckerPragerCoefficients& k,
                                                           const Invariants& inv,
                                                           const SymTensor& eps) {
  PlasticState p;
  p.s = inv.s;
  const double J2 = inv.J2, I1 = inv.I1;
  p.sqrtJ2 = std::sqrt(J2);
  const double f = p.sqrtJ2 + k.alphaPhi * I1 - k.kc; // eq. 5
  const double scale = k.kc + std::abs(k.alphaPhi * I1) + p.sqrtJ2;
  // At the apex (s = 0) the flow direction s/sqrt(J2) is undefined: the step is taken
  // elastically and the tension-cracking correction brings the stress back.
  if (!(p.sqrtJ2 > 1e-12 * scale) || f < -DruckerPragerCoefficients::onSurfaceTol * scale) return p;
  // eq. 8
  const double num =
      3.0 * k.alphaPhi * k.K * eps.trace() + (k.G / p.sqrtJ2) * DP::contract(p.s, eps);
  const double den = 9.0 * k.alphaPhi * k.alphaPsi * k.K + k.G;
  p.lambdaDot = std::max(0.0, num / den);
  return p;
}

PlasticState plasticState(const DruckerPragerCoefficients& k, const SymTensor& sigma,
                          const SymTensor& eps) {
  const Invariants inv(sigma);
  if (wellInsideCone(k, inv.I1, inv.J2)) {
    PlasticState p;
    p.s = inv.s;
    return p;
  }
  return plasticStateNearCone(k, inv, eps);
}

/// The plastic term of eq. 9, lambda_dot [3 alpha_psi K I + (G/sqrt(J2)) s].
SymTensor plasticRate(const DruckerPragerCoefficients& k, const PlasticState& p) {
  SymTensor r;
  if (p.lambdaDot == 0.0) return r;
  const double dev = p.lambdaDot * k.G / p.sqrtJ2;
  const double vol = p.lambdaDot * 3.0 * k.alphaPsi * k.K;
  for (int i = 0; i < 6; ++i)
    r[i] = dev * p.s[i];
  for (int i = 0; i < 3; ++i)
    r[i] += vol;
  return r;
}

/// Elastic and Jaumann part of eq. 9. The paper writes 2G eps_dot^ab + K eps_dot^gg
/// delta^ab; that is Hooke's law (eq. 4) only with the deviatoric strain rate in the first
/// term, which is what is used here: 2G eps_dot_dev + K tr(eps_dot) I.
SPH_ALWAYS_INLINE inline SymTensor elasticRate(const DruckerPragerCoefficients& k,
                                               const SymTensor& sigma, const SymTensor& eps,
                                               const Spin& w) {
  SymTensor r = jaumann(sigma, w);
  const double tr = eps.trace();
  for (int i = 0; i < 6; ++i)
    r[i] += 2.0 * k.G * eps[i];
  for (int i = 0; i < 3; ++i)
    r[i] += k.lame * tr;
  return r;
}

/// The common step of a point well inside the cone (integrate tests it on the invariants it
/// hands the general path): eq. 9 without the plastic term, and the new stress inside the cone
/// and below the apex, so nothing to return. The general path's
/// operations in its order (the same bits) without its temporaries and plastic terms, inlined
/// whole while the general path stays a call (generalStep): 30 ns a point, the general path 46
/// (one core, this file's compile options of lib/CMakeLists.txt). False: the general path.
SPH_ALWAYS_INLINE inline bool elasticStep(const DruckerPragerCoefficients& k, SymTensor& sigma,
                                          const SymTensor& eps, const Spin& w, double dt) {
  const SymTensor rate = elasticRate(k, sigma, eps, w);
  SymTensor next;
  for (int i = 0; i < 6; ++i)
    next[i] = sigma[i] + dt * rate[i]; // the general path subtracts a zero plastic rate
  // returnToYieldSurface's tests: below the apex and inside (or on) the cone.
  const double I1 = next.trace();
  if (I1 > k.apexI1) return false;
  const SymTensor sn = DP::deviator(next);
  const double limit = coneLimit(k, I1 / 3.0);
  if (!(0.5 * DP::contract(sn, sn) <= limit * limit)) return false;
  sigma = next;
  return true;
}

} // namespace

double DruckerPragerCoefficients::plasticMultiplierRate(const SymTensor& sigma,
                                                        const SymTensor& strainRate) const {
  return plasticState(*this, sigma, strainRate).lambdaDot;
}

SymTensor DruckerPragerCoefficients::stressRate(const SymTensor& sigma, const SymTensor& strainRate,
                                                const Spin& spin, double* lambdaDot) const {
  const PlasticState p = plasticState(*this, sigma, strainRate);
  if (lambdaDot) *lambdaDot = p.lambdaDot;
  SymTensor r = elasticRate(*this, sigma, strainRate, spin); // eq. 9
  if (p.lambdaDot > 0.0) {
    const SymTensor pr = plasticRate(*this, p);
    for (int i = 0; i < 6; ++i)
      r[i] -= pr[i];
  }
  return r;
}

namespace {

/// returnToYieldSurface, inlined into the general step.
SPH_ALWAYS_INLINE inline bool returnToCone(const DruckerPragerCoefficients& k, SymTensor& sigma) {
  bool changed = false;
  // Tension cracking (Bui et al. 2008): beyond the apex, -alpha_phi I1 + k_c < 0, the
  // hydrostatic part moves back to the apex I1 = k_c / alpha_phi (I1 = 0 when c = 0).
  // alpha_phi = 0 (phi = 0) is a cylinder: no apex (apexI1 infinite).
  if (const double I1 = sigma.trace(); I1 > k.apexI1) {
    const double shift = (I1 - k.apexI1) / 3.0;
    for (int i = 0; i < 3; ++i)
      sigma[i] -= shift;
    changed = true;
  }
  // Stress scaling (Bui et al. 2008): if sqrt(J2) > -alpha_phi I1 + k_c, scale the deviator
  // by r = (-alpha_phi I1 + k_c) / sqrt(J2), keeping I1.
  const double mean = sigma.trace() / 3.0;
  SymTensor s = DruckerPragerBui2008::deviator(sigma);
  const double J2 = 0.5 * DruckerPragerBui2008::contract(s, s);
  const double limit = coneLimit(k, mean);
  if (J2 <= limit * limit) return changed; // inside or on the cone, without the square root
  const double sqrtJ2 = std::sqrt(J2);
  if (sqrtJ2 > limit) {
    const double r = limit / sqrtJ2;
    for (int i = 0; i < 6; ++i)
      sigma[i] = r * s[i];
    for (int i = 0; i < 3; ++i)
      sigma[i] += mean;
    changed = true;
  }
  return changed;
}

} // namespace

bool DruckerPragerCoefficients::returnToYieldSurface(SymTensor& sigma) const {
  return returnToCone(*this, sigma);
}

namespace {

/// integrate() of a point on or near the cone, or one that the elastic step leaves outside it:
/// eq. 9 with its plastic term, the return to the yield surface and the plastic strain; inv of
/// sigma and whether it lies well inside the cone are integrate's. Not inlined, so that the elastic
/// step stays small.
[[gnu::noinline]] void generalStep(const DruckerPragerCoefficients& k, SymTensor& sigma,
                                   const SymTensor& strainRate, const Spin& spin, double dt,
                                   double& plasticStrain, const Invariants& inv, bool wellInside) {
  const PlasticState p =
      wellInside ? PlasticState{inv.s} : plasticStateNearCone(k, inv, strainRate);
  const SymTensor elastic = elasticRate(k, sigma, strainRate, spin);
  const SymTensor plastic = plasticRate(k, p);
  SymTensor next;
  for (int i = 0; i < 6; ++i)
    next[i] = sigma[i] + dt * (elastic[i] - plastic[i]); // eq. 9, explicit step
  const SymTensor beforeReturn = next;
  const bool corrected = returnToCone(k, next);
  if (p.lambdaDot > 0.0 || corrected) {
    // Plastic stress correction of the step, dsigma_p = C : deps_p: the eq. 9 term and the
    // stress scaling. Its deviator gives de_p = dev(dsigma_p) / 2G (the volumetric part, e.g.
    // tension cracking, does not count), and the equivalent plastic strain increment is the
    // von Mises measure sqrt(2/3 de_p:de_p) (e.g. de Souza Neto, Peric & Owen 2008,
    // Computational Methods for Plasticity, ch. 6).
    SymTensor dsp;
    for (int i = 0; i < 6; ++i)
      dsp[i] = dt * plastic[i] + (beforeReturn[i] - next[i]);
    const SymTensor dep = DruckerPragerBui2008::deviator(dsp);
    plasticStrain += std::sqrt(2.0 / 3.0 * DruckerPragerBui2008::contract(dep, dep)) / (2.0 * k.G);
  }
  sigma = next;
}

} // namespace

void DruckerPragerCoefficients::integrate(SymTensor& sigma, const SymTensor& strainRate,
                                          const Spin& spin, double dt,
                                          double& plasticStrain) const {
  const Invariants inv(sigma);
  const bool wellInside = wellInsideCone(*this, inv.I1, inv.J2);
  if (wellInside && elasticStep(*this, sigma, strainRate, spin, dt)) return;
  generalStep(*this, sigma, strainRate, spin, dt, plasticStrain, inv, wellInside);
}

DruckerPragerBui2008 DruckerPragerBui2008::fromDictionary(const Dictionary& d) {
  DruckerPragerBui2008 s;
  s.rho = d.getPositive("rho");
  s.E = d.getPositive("E");
  s.nu = d.get<double>("nu");
  if (s.nu <= -1.0 || s.nu >= 0.5) d.error("nu", "Poisson's ratio must lie in (-1, 0.5)");
  s.c = d.get<double>("c", 0.0);
  if (s.c < 0) d.error("c", "cohesion must not be negative");
  s.phi = d.get<double>("phi");
  if (s.phi < 0 || s.phi >= 90) d.error("phi", "friction angle must lie in [0, 90) degrees");
  s.psi = d.get<double>("psi", 0.0);
  if (s.psi < 0 || s.psi > s.phi) d.error("psi", "dilatancy angle must lie in [0, phi]");
  s.SRF = d.getPositive("SRF", 1.0);
  s.K0 = d.get<double>("K0", -1.0);
  const std::string cone =
      d.getChoice("coneMatch", {"planeStrain", "inner", "outer"}, "planeStrain");
  s.coneMatch = cone == "inner"   ? ConeMatch::Inner
                : cone == "outer" ? ConeMatch::Outer
                                  : ConeMatch::PlaneStrain;
  const std::vector<double> range =
      d.get<std::vector<double>>("densityRange", {s.densityMin, s.densityMax});
  if (range.size() != 2 || !(range[0] > 0.0) || !(range[0] <= 1.0) || !(range[1] >= 1.0))
    d.error("densityRange", "expected (min max) relative to rho, 0 < min <= 1 <= max");
  s.densityMin = range[0];
  s.densityMax = range[1];
  if (const Dictionary* a = d.findSubDict("artificialStress")) {
    s.artificialStressEpsilon = a->get<double>("epsilon", s.artificialStressEpsilon);
    s.artificialStressN = a->get<double>("n", s.artificialStressN);
  }
  if (const Dictionary* v = d.findSubDict("viscosity")) {
    s.alpha = v->get<double>("alpha", s.alpha);
    s.beta = v->get<double>("beta", s.beta);
  }
  return s;
}

void DruckerPragerBui2008::describe(std::ostream& os) const {
  os << "Drucker-Prager, rho " << rho << ", E " << E << ", nu " << nu << ", c " << c << ", phi "
     << phi << ", psi " << psi << ", SRF " << SRF << "\n"
     << "    G " << shearModulus() << ", K " << bulkModulus() << ", alpha_phi " << alphaPhi()
     << ", alpha_psi " << alphaPsi() << ", k_c " << kc() << ", sound speed " << soundSpeed()
     << " m/s, artificial stress eps " << artificialStressEpsilon << " n " << artificialStressN
     << ", density range " << densityMin * rho << " - " << densityMax * rho << " kg/m^3\n";
}

} // namespace sph
