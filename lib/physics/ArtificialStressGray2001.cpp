#include "physics/ArtificialStressGray2001.hpp"

#include <Eigen/Eigenvalues>

namespace sph {

SymTensor artificialStressOf(const SymTensor& sigma, double rho, double epsilon) {
  // R^aa = -eps sigma^aa / rho^2 for tensile principal stresses, rotated back from the
  // principal frame.
  const double k = -epsilon / (rho * rho);
  const double xx = sigma[SymTensor::XX], yy = sigma[SymTensor::YY], zz = sigma[SymTensor::ZZ];
  const double xy = sigma[SymTensor::XY], yz = sigma[SymTensor::YZ], xz = sigma[SymTensor::XZ];
  SymTensor R;
  if (xz == 0.0 && yz == 0.0) {
    // z is a principal direction (always so in plane strain): the in-plane 2x2 block
    // analytically, eigenvalues m +- r, first eigenvector at angle theta with
    // cos 2theta = d/r, sin 2theta = xy/r.
    if (zz > 0.0) R[SymTensor::ZZ] = k * zz;
    const double m = 0.5 * (xx + yy), d = 0.5 * (xx - yy);
    const double r = std::sqrt(d * d + xy * xy);
    const double l1 = m + r, l2 = m - r;
    if (l1 <= 0.0) return R;
    const double R1 = k * l1, R2 = l2 > 0.0 ? k * l2 : 0.0;
    if (r == 0.0) {
      R[SymTensor::XX] = R[SymTensor::YY] = R1;
      return R;
    }
    const double mean = 0.5 * (R1 + R2), half = 0.5 * (R1 - R2);
    R[SymTensor::XX] = mean + half * d / r;
    R[SymTensor::YY] = mean - half * d / r;
    R[SymTensor::XY] = half * xy / r;
    return R;
  }
  // Gershgorin: every eigenvalue <= 0 when every row's centre + radius is, the common
  // compressive case, which needs no eigen-decomposition.
  const double axy = std::abs(xy), ayz = std::abs(yz), axz = std::abs(xz);
  if (xx + axy + axz <= 0.0 && yy + axy + ayz <= 0.0 && zz + axz + ayz <= 0.0) return R;
  Eigen::SelfAdjointEigenSolver<Mat3> es;
  es.computeDirect(sigma.matrix());
  Vec3 l = es.eigenvalues();
  for (int i = 0; i < 3; ++i)
    l(i) = l(i) > 0.0 ? k * l(i) : 0.0;
  const Mat3& V = es.eigenvectors();
  return SymTensor::fromMatrix(V * l.asDiagonal() * V.transpose());
}

} // namespace sph
