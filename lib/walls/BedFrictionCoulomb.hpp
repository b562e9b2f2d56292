#pragma once
// Coulomb bed friction for soil on a wall patch with friction angle delta (share/docs/sphSolve.md,
// "The method"), on the ghost-stress boundary of Bui et al. (2008), section 4.3, where a wall
// particle carries the soil's stress extrapolated to it. The law acts on each pair of a soil
// particle i and a wall particle w, on the wall's plane (normal n into the soil, WallNormal.hpp):
// the pair's stress P = sigma_i + sigma_w has the traction t = P n, normal part P_n = n . t
// (compression negative) and tangential part tau = t - P_n n. Its tangential traction becomes
//   sticking:                    tau, limited to tan(delta) |P_n|;
//   sliding (i's slip u along the wall):  tan(delta) |P_n| u / |u|,
// the two blended by the particle's slip speed against the speed that full friction takes
// off in a time step (bedFrictionBlend), because an explicit friction force that could reverse
// the slip within one step makes the bed layer of a soil column at rest chatter at the
// friction's velocity step. Sliding friction does not wait for the soil's own shear to reach
// the limit: a thin sheet running out along the bed, whose stress sits near the cone's apex,
// meets the full tan(delta) of its weight (a limit on the soil's extrapolated shear alone
// brakes it at a fraction of tan(delta) g).
#include "core/Types.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

/// The tangential tractions of a pair stress P on the plane of unit normal n (bedPairTraction).
template <int Dim>
struct BedPairTraction {
  Vec<Dim> tau = Vec<Dim>::Zero();       // the pair's own tangential traction
  Vec<Dim> stick = Vec<Dim>::Zero();     // tau limited to tan(delta) |P_n|
  Vec<Dim> slide = Vec<Dim>::Zero();     // tan(delta) |P_n| along the slip
  Vec<Dim> slipAlong = Vec<Dim>::Zero(); // the slip's tangential part
  double limit = 0.0;                    // tan(delta) |P_n|
};

/// The pair stress P's tractions on the plane of unit normal n, tanDelta = tan(delta) >= 0,
/// `slip` the soil particle's velocity relative to the wall (its normal part is ignored).
template <int Dim>
inline BedPairTraction<Dim> bedPairTraction(const SymTensor& P, const Vec<Dim>& n, double tanDelta,
                                            const Vec<Dim>& slip) {
  BedPairTraction<Dim> b;
  const Vec<Dim> t = stressDot<Dim>(P, n);
  const double pn = t.dot(n);
  b.tau = t - pn * n;
  b.limit = tanDelta * std::max(-pn, 0.0);
  const double tauNorm = b.tau.norm();
  b.stick = tauNorm > b.limit ? Vec<Dim>((b.limit / tauNorm) * b.tau) : b.tau;
  b.slipAlong = slip - slip.dot(n) * n;
  const double u = b.slipAlong.norm();
  if (u > 0.0) b.slide = (b.limit / u) * b.slipAlong;
  return b;
}

/// The sliding share of a particle's bed traction: its slip speed against the speed that full
/// friction (acceleration aFull) takes off in the time scale dt; 1 beyond it.
inline double bedFrictionBlend(double slipSpeed, double aFull, double dt) {
  const double stop = aFull * dt;
  return stop > 0.0 ? std::min(1.0, slipSpeed / stop) : (slipSpeed > 0.0 ? 1.0 : 0.0);
}

} // namespace sph
