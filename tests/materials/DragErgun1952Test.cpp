// The Ergun law's two terms (lib/materials/DragErgun1952.hpp).
#include "materials/DragErgun1952.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

TEST(DragErgun1952, DarcyAndForchheimerTermsOfTheErgunLaw) {
  // n 0.4, d 1 mm: k = 0.064e-6 / (150 0.36) = 1.185e-9 m^2; beta's linear part n^2 mu / k
  // is the Darcy drag per bulk volume (f = n grad p = n^2 mu / k v_r).
  DragErgun1952 e;
  e.porosity = 0.4;
  e.grainDiameter = 1e-3;
  EXPECT_NEAR(e.permeability(), 0.064e-6 / 54.0, 1e-15);
  EXPECT_NEAR(e.linear(), 0.16 * 1e-3 / e.permeability(), 1e-9 * e.linear());
  EXPECT_NEAR(e.quadratic(1000.0), 1.75 * 1000.0 * 0.6 / 1e-3, 1e-9);
}

} // namespace
} // namespace sph
