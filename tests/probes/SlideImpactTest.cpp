#include "probes/SlideImpact.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sph {
namespace {

// A centroid at c(t) = -0.3 + 2 t, its velocity 2 + t and its length 0.6 + 0.1 t, sampled
// every 0.1 s from `from`: it crosses the origin at t = 0.15 s.
SlideState movingSlide(double t) {
  return {t, -0.3 + 2 * t, 2 + t, 0.6 + 0.1 * t};
}

TEST(SlideImpact, CrossingInterpolatedBetweenTheBracketingSamples) {
  SlideImpact impact;
  for (int k = 0; k <= 5; ++k) {
    impact.add(movingSlide(0.1 * k));
    EXPECT_EQ(impact.crossing().has_value(), k >= 2) << "sample " << k;
  }
  const SlideState c = *impact.crossing();
  EXPECT_NEAR(c.time, 0.15, 1e-12);
  EXPECT_EQ(c.centroid, 0.0);
  EXPECT_NEAR(c.velocity, 2.15, 1e-12);
  EXPECT_NEAR(c.length, 0.615, 1e-12);
}

TEST(SlideImpact, UnevenBracketIsInterpolatedInThePosition) {
  // From -0.1 at t = 1 to +0.3 at t = 2: a quarter of the way, t = 1.25.
  SlideImpact impact;
  impact.add({1.0, -0.1, 4.0, 0.5});
  impact.add({2.0, 0.3, 8.0, 0.9});
  EXPECT_NEAR(impact.crossing()->time, 1.25, 1e-12);
  EXPECT_NEAR(impact.crossing()->velocity, 5.0, 1e-12);
  EXPECT_NEAR(impact.crossing()->length, 0.6, 1e-12);
}

TEST(SlideImpact, OnlyTheFirstCrossingFromBehindCounts) {
  SlideImpact impact;
  impact.add({0.0, 0.2, 1.0, 0.5}); // starting beyond the origin is no crossing
  impact.add({0.1, -0.2, -1.0, 0.5});
  EXPECT_FALSE(impact.crossing());
  impact.add({0.2, 0.2, 3.0, 0.5});
  impact.add({0.3, -0.2, -3.0, 0.5});
  impact.add({0.4, 0.6, 5.0, 0.5});
  EXPECT_NEAR(impact.crossing()->time, 0.15, 1e-12);
  EXPECT_NEAR(impact.crossing()->velocity, 1.0, 1e-12);
}

TEST(SlideImpact, SampleWithoutSlideEndsTheBracket) {
  SlideImpact impact;
  const double nan = std::nan("");
  impact.add({0.0, -0.2, 1.0, 0.5});
  impact.add({0.1, nan, nan, nan});
  impact.add({0.2, 0.2, 1.0, 0.5});
  EXPECT_FALSE(impact.crossing());
  impact.add({0.3, nan, nan, nan});
  EXPECT_FALSE(impact.crossing());
}

} // namespace
} // namespace sph
