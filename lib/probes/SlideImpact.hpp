#pragma once
// The moment a slide's centroid crosses the slope's origin downslope: with the origin on the
// shoreline, Heller & Hager's (2010) impact, whose centroid velocity V_s enters their slide
// Froude number F = V_s / sqrt(g h). Between two samples that bracket the crossing every
// figure is interpolated linearly in the centroid's position.
#include <optional>

namespace sph {

/// One sample of a slide along its slope, from the slope's origin (positive downslope).
struct SlideState {
  double time = 0;
  double centroid = 0; // the centroid's position along the slope, m
  double velocity = 0; // the centroid velocity's component along the slope, m/s
  double length = 0;   // the body's length along the slope (SlideBody), m
};

class SlideImpact {
public:
  /// Samples in time order. A sample with a NaN centroid (no slide) is skipped and ends the
  /// bracket: the next sample starts a new one.
  void add(const SlideState& s);
  /// The first crossing from behind the origin (centroid < 0) to it or beyond; nothing yet
  /// when the samples have not bracketed one.
  const std::optional<SlideState>& crossing() const { return crossing_; }

private:
  std::optional<SlideState> last_, crossing_;
};

} // namespace sph
