// Stress update of a Drucker-Prager material point, Bui, Fukagawa, Sako & Ohno (2008), paper
// eqs. 3-9 (share/docs/materials.md, "Equations implemented"), one point at a time or several
// at once in SSE2 lanes (the same bits). Compression negative; 3x3 stress even in 2D (plane
// strain).
#include "materials/DruckerPragerBui2008.hpp"

#include "core/Inline.hpp"
#include "io/Dictionary.hpp"

#include <ostream>
#include <string>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
  double J2 = 0.0, I1 = 0.0;
  Invariants() = default;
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

#if defined(__SSE2__)

// The general step of several points at once, one per SSE2 lane: Lanes holds two points,
// LanesTwice four (two Lanes, each operation on both, so that their chains interleave in the
// instruction stream). Each operation is the scalar one lane by lane: the same bits (the
// portable x86-64 build has no FMA that could contract either).

/// Two points' values (lane 0 the first). GCC's and Clang's operators on vector types act lane
/// by lane.
using Lanes = __m128d;

/// Four points' values: lo the first two, hi the last two.
struct LanesTwice {
  Lanes lo, hi;
};
SPH_ALWAYS_INLINE inline LanesTwice operator+(LanesTwice a, LanesTwice b) {
  return {a.lo + b.lo, a.hi + b.hi};
}
SPH_ALWAYS_INLINE inline LanesTwice operator-(LanesTwice a, LanesTwice b) {
  return {a.lo - b.lo, a.hi - b.hi};
}
SPH_ALWAYS_INLINE inline LanesTwice operator*(LanesTwice a, LanesTwice b) {
  return {a.lo * b.lo, a.hi * b.hi};
}
SPH_ALWAYS_INLINE inline LanesTwice operator/(LanesTwice a, LanesTwice b) {
  return {a.lo / b.lo, a.hi / b.hi};
}
SPH_ALWAYS_INLINE inline LanesTwice operator-(LanesTwice a) {
  return {-a.lo, -a.hi};
}
SPH_ALWAYS_INLINE inline LanesTwice& operator+=(LanesTwice& a, LanesTwice b) {
  return a = a + b;
}
SPH_ALWAYS_INLINE inline LanesTwice& operator-=(LanesTwice& a, LanesTwice b) {
  return a = a - b;
}

/// The instructions the step needs beyond the arithmetic, for either width.
#define SPH_LANES_TWICE(name, intrinsic)                                                           \
  SPH_ALWAYS_INLINE inline Lanes name(Lanes a, Lanes b) {                                          \
    return intrinsic(a, b);                                                                        \
  }                                                                                                \
  SPH_ALWAYS_INLINE inline LanesTwice name(LanesTwice a, LanesTwice b) {                           \
    return {intrinsic(a.lo, b.lo), intrinsic(a.hi, b.hi)};                                         \
  }
SPH_LANES_TWICE(bitAnd, _mm_and_pd)
SPH_LANES_TWICE(bitOr, _mm_or_pd)
SPH_LANES_TWICE(bitAndNot, _mm_andnot_pd) // ~a & b
SPH_LANES_TWICE(lessThan, _mm_cmplt_pd)
SPH_LANES_TWICE(greaterThan, _mm_cmpgt_pd)
SPH_LANES_TWICE(notEqual, _mm_cmpneq_pd)
SPH_LANES_TWICE(notLessEqual, _mm_cmpnle_pd) // true where either is NaN
SPH_LANES_TWICE(maximum, _mm_max_pd)         // a > b ? a : b
#undef SPH_LANES_TWICE
SPH_ALWAYS_INLINE inline Lanes squareRoot(Lanes a) {
  return _mm_sqrt_pd(a);
}
SPH_ALWAYS_INLINE inline LanesTwice squareRoot(LanesTwice a) {
  return {_mm_sqrt_pd(a.lo), _mm_sqrt_pd(a.hi)};
}

template <class L>
constexpr int laneCount = sizeof(L) / sizeof(double);

/// Every lane v.
template <class L>
SPH_ALWAYS_INLINE inline L all(double v) {
  if constexpr (laneCount<L> == 2)
    return _mm_set1_pd(v);
  else
    return {_mm_set1_pd(v), _mm_set1_pd(v)};
}
/// Lane l value(l).
template <class L, class F>
SPH_ALWAYS_INLINE inline L gather(F value) {
  if constexpr (laneCount<L> == 2)
    return _mm_set_pd(value(1), value(0));
  else
    return {_mm_set_pd(value(1), value(0)), _mm_set_pd(value(3), value(2))};
}
/// All bits set in lane l where flag(l).
template <class L, class F>
SPH_ALWAYS_INLINE inline L gatherMask(F flag) {
  const auto pairMask = [&](int l) {
    return _mm_castsi128_pd(
        _mm_set_epi64x(-static_cast<long long>(flag(l + 1)), -static_cast<long long>(flag(l))));
  };
  if constexpr (laneCount<L> == 2)
    return pairMask(0);
  else
    return {pairMask(0), pairMask(2)};
}
/// Lane l into place(l).
template <class F>
SPH_ALWAYS_INLINE inline void scatter(Lanes v, F place, int first = 0) {
  _mm_storel_pd(&place(first), v);
  _mm_storeh_pd(&place(first + 1), v);
}
template <class F>
SPH_ALWAYS_INLINE inline void scatter(LanesTwice v, F place) {
  scatter(v.lo, place, 0);
  scatter(v.hi, place, 2);
}

/// mask ? ifTrue : otherwise, lane by lane.
template <class L>
SPH_ALWAYS_INLINE inline L pick(L mask, L ifTrue, L otherwise) {
  return bitOr(bitAnd(mask, ifTrue), bitAndNot(mask, otherwise));
}
/// std::max(0.0, x): x where 0 < x, else +0 (NaN included), as MAXPD(x, 0) gives.
template <class L>
SPH_ALWAYS_INLINE inline L positivePart(L x) {
  return maximum(x, all<L>(0.0));
}
/// std::abs: the sign bit cleared.
template <class L>
SPH_ALWAYS_INLINE inline L absolute(L x) {
  return bitAndNot(all<L>(-0.0), x);
}

/// A SymTensor of each point, component by component.
template <class L>
struct SymLanes {
  L c[6];
  SymLanes() : c{} {}
  /// Lane l's tensor tensor(l).
  template <class F>
  static SymLanes gathered(F tensor) {
    SymLanes r;
    for (int i = 0; i < 6; ++i)
      r.c[i] = gather<L>([&](int l) { return tensor(l)[i]; });
    return r;
  }
  L& operator[](int k) { return c[k]; }
  L operator[](int k) const { return c[k]; }
  L trace() const { return c[0] + c[1] + c[2]; }
};

template <class L>
SPH_ALWAYS_INLINE inline SymLanes<L> deviator(const SymLanes<L>& s) {
  SymLanes<L> d = s;
  const L m = s.trace() / all<L>(3.0);
  for (int i = 0; i < 3; ++i)
    d[i] -= m;
  return d;
}
template <class L>
SPH_ALWAYS_INLINE inline L contract(const SymLanes<L>& a, const SymLanes<L>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] +
         all<L>(2.0) * (a[3] * b[3] + a[4] * b[4] + a[5] * b[5]);
}

/// jaumann() of each point.
template <class L>
SPH_ALWAYS_INLINE inline SymLanes<L> jaumann(const SymLanes<L>& s, L wxy, L wyz, L wxz) {
  const L sxx = s[SymTensor::XX], syy = s[SymTensor::YY], szz = s[SymTensor::ZZ];
  const L sxy = s[SymTensor::XY], syz = s[SymTensor::YZ], sxz = s[SymTensor::XZ];
  SymLanes<L> r;
  r[SymTensor::XX] = all<L>(2.0) * (wxy * sxy + wxz * sxz);
  r[SymTensor::YY] = all<L>(2.0) * (-wxy * sxy + wyz * syz);
  r[SymTensor::ZZ] = all<L>(-2.0) * (wxz * sxz + wyz * syz);
  r[SymTensor::XY] = wxy * (syy - sxx) + wxz * syz + wyz * sxz;
  r[SymTensor::YZ] = wyz * (szz - syy) - wxy * sxz - wxz * sxy;
  r[SymTensor::XZ] = wxz * (szz - sxx) + wxy * syz - wyz * sxy;
  return r;
}

/// generalStep() of laneCount<L> points, point l in lane l (pt[l], its sigma's invariants
/// inv[l], wellInside[l]): its operations in its order, its branches lane masks (a value a lane
/// does not take is computed and dropped, never stored).
template <class L>
[[gnu::noinline]] void generalStepLanes(const DruckerPragerCoefficients& k,
                                        const StressPoint* const* pt, const Invariants* const* inv,
                                        const bool* wellInside, double dt) {
  const auto s = SymLanes<L>::gathered([&](int l) -> const SymTensor& { return inv[l]->s; });
  const auto eps =
      SymLanes<L>::gathered([&](int l) -> const SymTensor& { return *pt[l]->strainRate; });
  const auto sigma =
      SymLanes<L>::gathered([&](int l) -> const SymTensor& { return *pt[l]->sigma; });
  const L I1 = gather<L>([&](int l) { return inv[l]->I1; });
  // plasticStateNearCone, eq. 8; lambdaDot 0 well inside the cone, at the apex, off the cone.
  const L sqrtJ2 = squareRoot(gather<L>([&](int l) { return inv[l]->J2; }));
  const L f = sqrtJ2 + all<L>(k.alphaPhi) * I1 - all<L>(k.kc); // eq. 5
  const L scale = all<L>(k.kc) + absolute(all<L>(k.alphaPhi) * I1) + sqrtJ2;
  const L nearCone =
      bitAndNot(bitOr(gatherMask<L>([&](int l) { return wellInside[l]; }),
                      lessThan(f, all<L>(-DruckerPragerCoefficients::onSurfaceTol) * scale)),
                greaterThan(sqrtJ2, all<L>(1e-12) * scale));
  const L num =
      all<L>(3.0 * k.alphaPhi * k.K) * eps.trace() + (all<L>(k.G) / sqrtJ2) * contract(s, eps);
  const double den = 9.0 * k.alphaPhi * k.alphaPsi * k.K + k.G;
  const L lambdaDot = bitAnd(nearCone, positivePart(num / all<L>(den)));
  // plasticRate
  const L loading = notEqual(lambdaDot, all<L>(0.0));
  const L dev = lambdaDot * all<L>(k.G) / sqrtJ2;
  const L vol = lambdaDot * all<L>(3.0) * all<L>(k.alphaPsi) * all<L>(k.K);
  SymLanes<L> plastic;
  for (int i = 0; i < 6; ++i)
    plastic[i] = dev * s[i];
  for (int i = 0; i < 3; ++i)
    plastic[i] += vol;
  for (int i = 0; i < 6; ++i)
    plastic[i] = bitAnd(loading, plastic[i]);
  // elasticRate
  SymLanes<L> elastic = jaumann(sigma, gather<L>([&](int l) { return pt[l]->spin->xy; }),
                                gather<L>([&](int l) { return pt[l]->spin->yz; }),
                                gather<L>([&](int l) { return pt[l]->spin->xz; }));
  const L tr = eps.trace();
  for (int i = 0; i < 6; ++i)
    elastic[i] += all<L>(2.0 * k.G) * eps[i];
  for (int i = 0; i < 3; ++i)
    elastic[i] += all<L>(k.lame) * tr;
  SymLanes<L> next;
  for (int i = 0; i < 6; ++i)
    next[i] = sigma[i] + all<L>(dt) * (elastic[i] - plastic[i]); // eq. 9, explicit step
  const SymLanes<L> beforeReturn = next;
  // returnToCone: tension cracking, then the stress scaling.
  const L I1next = next.trace();
  const L beyondApex = greaterThan(I1next, all<L>(k.apexI1));
  const L shift = (I1next - all<L>(k.apexI1)) / all<L>(3.0);
  for (int i = 0; i < 3; ++i)
    next[i] = pick(beyondApex, next[i] - shift, next[i]);
  const L mean = next.trace() / all<L>(3.0);
  const SymLanes<L> sn = deviator(next);
  const L J2next = all<L>(0.5) * contract(sn, sn);
  const L limit = positivePart(all<L>(k.kc) - all<L>(k.alphaPhi * 3.0) * mean); // coneLimit
  const L sqrtJ2next = squareRoot(J2next);
  const L scaled = bitAnd(notLessEqual(J2next, limit * limit), greaterThan(sqrtJ2next, limit));
  const L r = limit / sqrtJ2next;
  for (int i = 0; i < 6; ++i) {
    L onCone = r * sn[i];
    if (i < 3) onCone += mean;
    next[i] = pick(scaled, onCone, next[i]);
  }
  // The plastic strain increment of generalStep.
  const L plasticStep = bitOr(greaterThan(lambdaDot, all<L>(0.0)), bitOr(beyondApex, scaled));
  SymLanes<L> dsp;
  for (int i = 0; i < 6; ++i)
    dsp[i] = all<L>(dt) * plastic[i] + (beforeReturn[i] - next[i]);
  const SymLanes<L> dep = deviator(dsp);
  const L before = gather<L>([&](int l) { return *pt[l]->plasticStrain; });
  const L increment = squareRoot(all<L>(2.0 / 3.0) * contract(dep, dep)) / all<L>(2.0 * k.G);
  scatter(pick(plasticStep, before + increment, before),
          [&](int l) -> double& { return *pt[l]->plasticStrain; });
  for (int i = 0; i < 6; ++i)
    scatter(next[i], [&](int l) -> double& { return (*pt[l]->sigma)[i]; });
}

#endif

/// integrate() of N points at once: each point's invariants and elastic step on its own, then
/// the points on the general path four or two at a time in lanes (generalStepLanes), the last
/// one alone.
template <int N>
void integrateLanes(const DruckerPragerCoefficients& k, const StressPoint* const* pt, double dt) {
  Invariants invariants[N];
  const Invariants* inv[N];
  bool wellInside[N];
  int general[N], count = 0;
  for (int l = 0; l < N; ++l) {
    invariants[l] = Invariants(*pt[l]->sigma);
    inv[l] = &invariants[l];
    wellInside[l] = wellInsideCone(k, inv[l]->I1, inv[l]->J2);
    if (!(wellInside[l] && elasticStep(k, *pt[l]->sigma, *pt[l]->strainRate, *pt[l]->spin, dt)))
      general[count++] = l;
  }
  int done = 0;
#if defined(__SSE2__)
  const auto lanesFrom = [&]<class L>(int first) {
    const StressPoint* p[laneCount<L>];
    const Invariants* in[laneCount<L>];
    bool w[laneCount<L>];
    for (int l = 0; l < laneCount<L>; ++l) {
      const int g = general[first + l];
      p[l] = pt[g];
      in[l] = inv[g];
      w[l] = wellInside[g];
    }
    generalStepLanes<L>(k, p, in, w, dt);
  };
  if constexpr (N >= 4)
    for (; done + 4 <= count; done += 4)
      lanesFrom.template operator()<LanesTwice>(done);
  for (; done + 2 <= count; done += 2)
    lanesFrom.template operator()<Lanes>(done);
#endif
  for (; done < count; ++done) {
    const int g = general[done];
    generalStep(k, *pt[g]->sigma, *pt[g]->strainRate, *pt[g]->spin, dt, *pt[g]->plasticStrain,
                *inv[g], wellInside[g]);
  }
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

template <int N>
void DruckerPragerCoefficients::integrateTogether(const StressPoint (&points)[N], double dt) const {
  const StressPoint* pt[N];
  for (int l = 0; l < N; ++l)
    pt[l] = &points[l];
  integrateLanes<N>(*this, pt, dt);
}
template void DruckerPragerCoefficients::integrateTogether<2>(const StressPoint (&)[2],
                                                              double) const;
template void DruckerPragerCoefficients::integrateTogether<4>(const StressPoint (&)[4],
                                                              double) const;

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
