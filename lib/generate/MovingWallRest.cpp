#include "generate/MovingWallRest.hpp"

#include "generate/PointHash.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

template <int Dim>
std::vector<char>
takenByMovingWallsAtRest(const std::vector<WallPoint<Dim>>& points,
                         const std::vector<std::shared_ptr<const PrescribedMotion<Dim>>>& motions,
                         double dp) {
  std::vector<char> taken(points.size(), 0);
  for (std::size_t k = 0; k < motions.size(); ++k) {
    const PrescribedMotion<Dim>* m = motions[k].get();
    const std::optional<double> end = m ? m->restTime() : std::nullopt;
    if (!end || *end <= 0) continue;
    std::vector<Vec<Dim>> mine;
    PointHash<Dim> rest(dp);
    double reach = 0; // the farthest particle from the rotation's origin, bounding its sweep
    for (const WallPoint<Dim>& w : points)
      if (w.input == int(k)) {
        mine.push_back(w.position);
        rest.insert(m->move(w.position, 0.0, *end));
        reach = std::max(reach, w.position.norm());
      }
    std::vector<std::size_t> candidates;
    PointHash<Dim> others(dp); // the fixed particles it would not take
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (motions[points[i].input]) continue;
      if (rest.anyWithin(points[i].position, 0.5 * dp))
        candidates.push_back(i);
      else
        others.insert(points[i].position);
    }
    if (candidates.empty()) continue;
    // Its way, in steps of at most dp/4 of the translation and the rotation's sweep.
    double way = 0;
    const int fine = 1000;
    for (int s = 1; s <= fine; ++s) {
      const double t0 = *end * (s - 1) / fine, t1 = *end * s / fine;
      way += (m->translation(t1) - m->translation(t0)).norm() +
             std::abs(m->angle(t1) - m->angle(t0)) * (reach + m->translation(t1).norm());
    }
    const long steps = std::max(1L, long(std::ceil(way / (0.25 * dp))));
    bool through = false;
    for (long s = 1; s <= steps && !through; ++s) {
      const double t = *end * double(s) / double(steps);
      for (const Vec<Dim>& x : mine)
        if (others.anyWithin(m->move(x, 0.0, t), 0.5 * dp)) {
          through = true;
          break;
        }
    }
    if (!through)
      for (std::size_t i : candidates)
        taken[i] = 1;
  }
  return taken;
}

template std::vector<char>
takenByMovingWallsAtRest<2>(const std::vector<WallPoint<2>>&,
                            const std::vector<std::shared_ptr<const PrescribedMotion<2>>>&, double);
template std::vector<char>
takenByMovingWallsAtRest<3>(const std::vector<WallPoint<3>>&,
                            const std::vector<std::shared_ptr<const PrescribedMotion<3>>>&, double);

} // namespace sph
