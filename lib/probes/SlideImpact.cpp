#include "probes/SlideImpact.hpp"

#include <cmath>

namespace sph {

void SlideImpact::add(const SlideState& s) {
  if (std::isnan(s.centroid)) {
    last_.reset();
    return;
  }
  if (!crossing_ && last_ && last_->centroid < 0 && s.centroid >= 0) {
    const double w = -last_->centroid / (s.centroid - last_->centroid);
    const auto at = [w](double a, double b) { return a + w * (b - a); };
    crossing_ = SlideState{at(last_->time, s.time), 0.0, at(last_->velocity, s.velocity),
                           at(last_->length, s.length)};
  }
  last_ = s;
}

} // namespace sph
