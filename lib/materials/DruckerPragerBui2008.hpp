#pragma once
// Elastic–perfectly plastic Drucker–Prager soil of Bui et al. (2008), paper eqs. 3-9, 14:
// `type druckerPrager;` (a soil model of materials/SoilModel.hpp). Parameters and the constants
// derived from them; the stress update of a material point (DruckerPragerBui2008.cpp) is
// pure: the SPH solver calls it for four particles at a time (integrateTogether).
//
// Conventions: stress in Pa, compression negative, always 3x3 (2D is plane strain: sigma_zz
// evolves with eps_dot_zz = 0). Strain rates are tensor components (eps_dot_xy =
// (dv_x/dy + dv_y/dx)/2, not the engineering shear), spin as in materials/Spin.hpp.
#include "core/Types.hpp"
#include "materials/Spin.hpp"

#include <algorithm>
#include <cmath>
#include <iosfwd>
#include <limits>
#include <numbers>

namespace sph {

class Dictionary;
struct DruckerPragerCoefficients;

/// One material point of a stress update of several points at once: its stress and plastic
/// strain, updated in place, and its kinematics.
struct StressPoint {
  SymTensor* sigma;
  const SymTensor* strainRate;
  const Spin* spin;
  double* plasticStrain;
};

/// How the Drucker-Prager cone is matched to Mohr-Coulomb (`coneMatch`, share/docs/materials.md):
/// PlaneStrain (default), or the 3D cones through the compression (Outer) or extension
/// (Inner) meridians.
enum class ConeMatch { PlaneStrain, Inner, Outer };

struct DruckerPragerBui2008 {
  double rho = 2000.0;                  // bulk density, kg/m^3
  double E = 1e7;                       // Young's modulus, Pa
  double nu = 0.3;                      // Poisson's ratio
  double c = 0.0;                       // cohesion, Pa
  double phi = 30.0;                    // friction angle, degrees
  double psi = 0.0;                     // dilatancy angle, degrees
  double SRF = 1.0;                     // strength reduction factor (eq. 14)
  double K0 = -1.0;                     // lateral earth pressure at rest; < 0: nu/(1-nu)
  double artificialStressEpsilon = 0.5; // Gray, Monaghan & Swift (2001)
  double artificialStressN = 2.55;
  // Bounds of the bulk density by the continuity equation, relative to rho: a granular body
  // packs and dilates only so far. A free-surface particle's SPH velocity divergence reads the
  // spreading of a thinning front as growth of its volume (the kernel is cut off above it), and
  // nothing in the stress, which does not depend on the density, pulls it back: without a bound
  // such a particle thins out until its density turns negative (share/docs/materials.md,
  // "Density range").
  double densityMin = 0.98, densityMax = 1.02;
  double alpha = 0.1; // artificial viscosity
  double beta = 0.0;
  ConeMatch coneMatch = ConeMatch::PlaneStrain; // Mohr-Coulomb match of alpha_phi, k_c

  /// The `type` that names the model in constant/materials.
  static constexpr const char* type = "druckerPrager";
  /// Reads a `type druckerPrager;` material (share/docs/materials.md, "Drucker–Prager soil").
  static DruckerPragerBui2008 fromDictionary(const Dictionary& dict);
  /// Its parameters and derived constants, for the run log.
  void describe(std::ostream& os) const;

  double shearModulus() const { return E / (2.0 * (1.0 + nu)); }
  double bulkModulus() const { return E / (3.0 * (1.0 - 2.0 * nu)); }
  /// P-wave speed sqrt((K + 4G/3)/rho), the soil's time step limit (share/docs/materials.md).
  double soundSpeed() const {
    return std::sqrt((bulkModulus() + 4.0 * shearModulus() / 3.0) / rho);
  }
  double restK0() const { return K0 >= 0 ? K0 : nu / (1.0 - nu); }

  // Eq. 14: reduced strength.
  double reducedCohesion() const { return c / SRF; }
  double reducedPhiRad() const { return std::atan(std::tan(deg(phi)) / SRF); }
  double reducedPsiRad() const { return std::min(deg(psi), reducedPhiRad()); }

  // Match to Mohr-Coulomb (share/docs/materials.md, "Cone constants"), plane strain unless
  // coneMatch says otherwise.
  double alphaPhi() const { return coneAlpha(reducedPhiRad(), coneMatch); }
  double alphaPsi() const { return coneAlpha(reducedPsiRad(), coneMatch); }
  double kc() const { return reducedCohesion() * coneKcOverC(reducedPhiRad(), coneMatch); }

  static double deg(double d) { return d * std::numbers::pi / 180.0; }
  static double planeStrainAlpha(double angleRad) {
    const double t = std::tan(angleRad);
    return t / std::sqrt(9.0 + 12.0 * t * t);
  }
  /// alpha of the cone: plane strain tan/sqrt(9 + 12 tan^2); outer (inner) 3D cone
  /// 2 sin / (sqrt(3) (3 -+ sin)).
  static double coneAlpha(double angleRad, ConeMatch m) {
    if (m == ConeMatch::PlaneStrain) return planeStrainAlpha(angleRad);
    const double s = std::sin(angleRad);
    return 2.0 * s / (std::sqrt(3.0) * (m == ConeMatch::Outer ? 3.0 - s : 3.0 + s));
  }
  /// k_c / c of the cone: plane strain 3/sqrt(9 + 12 tan^2); outer (inner) 3D cone
  /// 6 cos / (sqrt(3) (3 -+ sin)).
  static double coneKcOverC(double phiRad, ConeMatch m) {
    if (m == ConeMatch::PlaneStrain) {
      const double t = std::tan(phiRad);
      return 3.0 / std::sqrt(9.0 + 12.0 * t * t);
    }
    const double s = std::sin(phiRad);
    return 6.0 * std::cos(phiRad) / (std::sqrt(3.0) * (m == ConeMatch::Outer ? 3.0 - s : 3.0 + s));
  }

  // --- Stress invariants (compression negative) ---
  static double I1(const SymTensor& s) { return s.trace(); }
  /// s = sigma - (I1/3) I.
  static SymTensor deviator(const SymTensor& s) {
    SymTensor d = s;
    const double m = s.trace() / 3.0;
    d[SymTensor::XX] -= m;
    d[SymTensor::YY] -= m;
    d[SymTensor::ZZ] -= m;
    return d;
  }
  /// a:b of two symmetric tensors (off-diagonal terms counted twice).
  static double contract(const SymTensor& a, const SymTensor& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] +
           2.0 * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5]);
  }
  /// J2 = s:s / 2.
  static double J2(const SymTensor& s) {
    const SymTensor d = deviator(s);
    return 0.5 * contract(d, d);
  }

  // --- The stress update of one material point; each forwards to coefficients(), which
  // evaluates the trigonometry: a hot loop should hoist `const auto k = coefficients();`.
  DruckerPragerCoefficients coefficients() const;

  /// Eq. 5: f = sqrt(J2) + alpha_phi I1 - k_c.
  double yieldFunction(const SymTensor& sigma) const;
  /// Eq. 8 when sigma is on the yield surface (f >= -tol) and loading, else 0.
  double plasticMultiplierRate(const SymTensor& sigma, const SymTensor& strainRate) const;
  /// Eq. 9: Jaumann rate + 2G eps_dot_dev + K tr(eps_dot) I - lambda_dot [3 alpha_psi K I +
  /// (G/sqrt(J2)) s]. lambdaDot, when given, receives the eq. 8 multiplier (0 if elastic).
  SymTensor stressRate(const SymTensor& sigma, const SymTensor& strainRate, const Spin& spin,
                       double* lambdaDot = nullptr) const;
  /// Bui et al. (2008) corrections after a stress update: tension cracking (a stress beyond
  /// the apex moves hydrostatically to it), then stress scaling of the deviator onto the cone.
  void returnToYieldSurface(SymTensor& sigma) const;
  /// One explicit step sigma += dt * stressRate, then returnToYieldSurface; adds the
  /// equivalent plastic strain increment sqrt(2/3 de_p:de_p) to plasticStrain, with
  /// de_p = dev(dsigma_p) / 2G and dsigma_p every plastic correction of the step (the eq. 9
  /// lambda_dot term and the stress scaling).
  void integrate(SymTensor& sigma, const SymTensor& strainRate, const Spin& spin, double dt,
                 double& plasticStrain) const;
};

/// The constants the stress update needs, evaluated once (no trigonometry per particle).
/// The functions are those of DruckerPragerBui2008 of the same names.
struct DruckerPragerCoefficients {
  double G = 0.0;        // shear modulus, Pa
  double K = 0.0;        // bulk modulus, Pa
  double alphaPhi = 0.0; // eq. 5
  double alphaPsi = 0.0; // eq. 7
  double kc = 0.0;       // eq. 5, Pa
  // Derived once here so that a point's update divides by nothing but 3:
  double lame = 0.0;                                       // K - 2G/3, Pa (Hooke's law, eq. 4)
  double apexI1 = std::numeric_limits<double>::infinity(); // k_c / alpha_phi (none: phi = 0)

  /// Relative tolerance of "on the yield surface": f >= -onSurfaceTol (k_c + |alpha_phi I1| +
  /// sqrt(J2)).
  static constexpr double onSurfaceTol = 1e-9;

  double yieldFunction(const SymTensor& sigma) const {
    return std::sqrt(DruckerPragerBui2008::J2(sigma)) + alphaPhi * sigma.trace() - kc;
  }
  double plasticMultiplierRate(const SymTensor& sigma, const SymTensor& strainRate) const;
  SymTensor stressRate(const SymTensor& sigma, const SymTensor& strainRate, const Spin& spin,
                       double* lambdaDot = nullptr) const;
  /// Returns true when it changed sigma.
  bool returnToYieldSurface(SymTensor& sigma) const;
  void integrate(SymTensor& sigma, const SymTensor& strainRate, const Spin& spin, double dt,
                 double& plasticStrain) const;
  /// integrate() of N = 2 or 4 distinct points over the same dt, the same bits as N calls: the
  /// points on the general path (the plastic one) go through it together, four or two at a
  /// time in SSE2 lanes, so that their chains of square roots and divisions overlap instead of
  /// following each other.
  template <int N>
  void integrateTogether(const StressPoint (&points)[N], double dt) const;
};

inline DruckerPragerCoefficients DruckerPragerBui2008::coefficients() const {
  DruckerPragerCoefficients k{shearModulus(), bulkModulus(), alphaPhi(), alphaPsi(), kc()};
  k.lame = k.K - 2.0 * k.G / 3.0;
  if (k.alphaPhi > 0.0) k.apexI1 = k.kc / k.alphaPhi;
  return k;
}
inline double DruckerPragerBui2008::yieldFunction(const SymTensor& sigma) const {
  return coefficients().yieldFunction(sigma);
}
inline double DruckerPragerBui2008::plasticMultiplierRate(const SymTensor& sigma,
                                                          const SymTensor& strainRate) const {
  return coefficients().plasticMultiplierRate(sigma, strainRate);
}
inline SymTensor DruckerPragerBui2008::stressRate(const SymTensor& sigma,
                                                  const SymTensor& strainRate, const Spin& spin,
                                                  double* lambdaDot) const {
  return coefficients().stressRate(sigma, strainRate, spin, lambdaDot);
}
inline void DruckerPragerBui2008::returnToYieldSurface(SymTensor& sigma) const {
  coefficients().returnToYieldSurface(sigma);
}
inline void DruckerPragerBui2008::integrate(SymTensor& sigma, const SymTensor& strainRate,
                                            const Spin& spin, double dt,
                                            double& plasticStrain) const {
  coefficients().integrate(sigma, strainRate, spin, dt, plasticStrain);
}

} // namespace sph
