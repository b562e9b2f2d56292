#include "probes/PointProbe.hpp"

#include "probes/ProbeFixture.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

TEST(PointProbe, ReproducesALinearFieldAtInteriorPoints) {
  ParticleSet<2> p;
  p.materialNames = {"water", "wall:tank"};
  const double dp = 0.02;
  test::addBlock<2>(p, 0, Role::Water, {0, 0}, {1, 0}, {0, 1}, 50, 40, dp, 1000);
  test::addBlock<2>(p, 1, Role::Wall, {0, -0.06}, {1, 0}, {0, 1}, 50, 3, dp, 1000);
  const double a = 1000, bx = 300, by = -9810;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2>& x = p.position[i];
    // Walls carry a wrong value: the probe must not see them.
    p.pressure[i] = p.role[i] == Role::Wall ? 1e9 : a + bx * x[0] + by * x[1];
    p.velocity[i] = Vec<2>(x[1], -2 * x[0]);
    p.stress[i][SymTensor::XY] = 5 * x[0]; // not the water's stress: that is -p I
  }
  const auto dir = test::freshFolder("pointProbe");
  const Dictionary d = Dictionary::fromString(
      "type points; fields (p U stress); points ((0.3 0.3) (0.517 0.411) (0.2 0.06) (5 5));");
  PointProbe<2> probe("probes", d, test::contextIn(dir));
  d.checkUnknownKeys();
  const auto v = probe.interpolate(test::viewOf(p, dp));
  ASSERT_EQ(v.size(), 3u);
  const std::vector<Vec<2>> pts{{0.3, 0.3}, {0.517, 0.411}, {0.2, 0.06}};
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Vec<2>& x = pts[k];
    const double exact = a + bx * x[0] + by * x[1];
    // Shepard's error on a linear field is the kernel's first moment, which vanishes on the
    // lattice's symmetry points and stays below 1e-3 dp |grad f| between them.
    const double tol = 2e-3 * dp;
    EXPECT_NEAR(v[0][k], exact, tol * std::hypot(bx, by)) << "point " << k;
    EXPECT_NEAR(v[1][2 * k], x[1], tol);
    EXPECT_NEAR(v[1][2 * k + 1], -2 * x[0], tol * 2);
    for (int c : {SymTensor::XX, SymTensor::YY, SymTensor::ZZ})
      EXPECT_NEAR(v[2][6 * k + c], -exact, tol * std::hypot(bx, by));
    EXPECT_EQ(v[2][6 * k + SymTensor::XY], 0.0);
  }
  EXPECT_NEAR(v[0][0], a + bx * 0.3 + by * 0.3, 1e-6); // a lattice point: exact
  EXPECT_TRUE(std::isnan(v[0][3]));                    // outside every particle's support
  probe.sample(test::viewOf(p, dp, 0.5));
  const auto rows = readProbeFile(dir / "postProcessing/probes/0/U.dat");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].size(), 1u + 4 * 2);
  std::filesystem::remove_all(dir);
}

TEST(PointProbe, UnknownFieldIsAnErrorWithSuggestion) {
  const Dictionary d = Dictionary::fromString("type points; fields (p Uu); points ((0 0));");
  try {
    PointProbe<2> probe("probes", d, test::contextIn("/tmp"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'U'"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace sph
