#pragma once
// Artificial viscosity Pi_ij of Monaghan (1992), Annu. Rev. Astron. Astrophys. 30, eq. 4.1, for
// approaching pairs only:
//   mu_ij = h v_ij.x_ij / (|x_ij|^2 + 0.01 h^2),  Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) /
//   rho_ij
namespace sph {

/// Pi_ij with 1 / (|x_ij|^2 + 0.01 h^2) and 1 / rho_ij given: the water pass gets both from
/// one division and shares the first with the density diffusion term.
inline double artificialViscosityMonaghan1992Inv(double vr, double invR2Eta2, double h,
                                                 double alpha, double beta, double cMean,
                                                 double invRhoMean) {
  if (vr >= 0.0) return 0.0;
  const double mu = h * vr * invR2Eta2;
  return (-alpha * cMean * mu + beta * mu * mu) * invRhoMean;
}

/// Pi_ij of a pair from r^2 + eta^2 and rho_i + rho_j: one division, and only for an
/// approaching pair (0 otherwise).
inline double artificialViscosityMonaghan1992Pair(double vr, double r2Eta2, double rhoSum, double h,
                                                  double alpha, double beta, double cMean) {
  if (vr >= 0.0) return 0.0;
  const double inv = 1.0 / (r2Eta2 * rhoSum);
  return artificialViscosityMonaghan1992Inv(vr, inv * rhoSum, h, alpha, beta, cMean,
                                            2.0 * inv * r2Eta2);
}

} // namespace sph
