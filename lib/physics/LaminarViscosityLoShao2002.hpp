#pragma once
// Laminar viscosity of Lo & Shao (2002), Appl. Ocean Res. 24:275-286, the viscous acceleration
// of particle i from its neighbours j:
//   (nu lap v)_i = sum_j 4 m_j nu (x_ij . grad_i W_ij) v_ij / ((rho_i + rho_j)(r^2 + 0.01 h^2))
// with r = |x_ij| and grad W = x_ij F_ij, so x_ij . grad W = F_ij r^2. Both functions give one
// pair's factor of v_ij (or of the ghost velocity's difference at a no-slip wall), each in the
// order of operations of its pass, so that either pass keeps its bits.
namespace sph {

/// m_j 4 nu r^2 F / ((r^2 + 0.01 h^2)(rho_i + rho_j)) with 1 / (r^2 + 0.01 h^2) given: the water
/// pass shares it with the artificial viscosity and the density diffusion.
inline double laminarViscosityLoShao2002Inv(double mj, double nu, double r2, double F,
                                            double invR2Eta2, double rhoSum) {
  return mj * 4.0 * nu * r2 * F * invR2Eta2 / rhoSum;
}

/// The same from r^2 + 0.01 h^2 and rho_i + rho_j: one division.
inline double laminarViscosityLoShao2002Pair(double mj, double nu, double r2, double F,
                                             double r2Eta2, double rhoSum) {
  return mj * 4.0 * nu * r2 * F / (r2Eta2 * rhoSum);
}

} // namespace sph
