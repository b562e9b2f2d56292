#pragma once
// Stress tensors for the point tests: diagonal and rotated ones, and a componentwise check.
#include "core/Types.hpp"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace sph::test {

inline double maxAbs(const SymTensor& a) {
  double m = 0.0;
  for (double v : a.c)
    m = std::max(m, std::abs(v));
  return m;
}

/// Every component of a equals b's to rel * max|b| (+ abs).
inline void expectTensorNear(const SymTensor& a, const SymTensor& b, double rel, double abs = 0.0) {
  const double tol = rel * maxAbs(b) + abs;
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}

inline SymTensor diag(double xx, double yy, double zz) {
  return SymTensor{{xx, yy, zz, 0, 0, 0}};
}

/// Q s Q^T.
inline SymTensor rotated(const Mat3& Q, const SymTensor& s) {
  return SymTensor::fromMatrix(Q * s.matrix() * Q.transpose());
}

} // namespace sph::test
