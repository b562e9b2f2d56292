#include "probes/SlideBody.hpp"

#include <algorithm>
#include <numeric>

namespace sph {

template <int Dim>
std::optional<SlideBody<Dim>> slideBody(const ParticleSet<Dim>& p,
                                        const std::vector<char>& materials, const Vec<Dim>& origin,
                                        const Vec<Dim>& d, double massFraction) {
  std::vector<std::size_t> members;
  std::vector<double> along(p.owned);
  SlideBody<Dim> b;
  for (std::size_t i = 0; i < p.owned; ++i) {
    if (p.role[i] == Role::Wall || p.material[i] >= materials.size() || !materials[p.material[i]])
      continue;
    members.push_back(i);
    along[i] = (p.position[i] - origin).dot(d);
    b.mass += p.mass[i];
    b.centroid += p.mass[i] * p.position[i];
    b.velocity += p.mass[i] * p.velocity[i];
  }
  if (members.empty() || !(b.mass > 0)) return std::nullopt;
  b.centroid /= b.mass;
  b.velocity /= b.mass;
  // Foremost first; ties by id, so that the answer does not depend on the particle order.
  std::sort(members.begin(), members.end(), [&](std::size_t i, std::size_t j) {
    return along[i] > along[j] || (along[i] == along[j] && p.id[i] < p.id[j]);
  });
  // The share is reached to rounding: a tie of particles holding exactly it reaches it.
  const double share = massFraction * b.mass * (1 - 1e-12);
  const auto reach = [&](auto first, auto last) {
    double counted = 0;
    for (auto k = first; k != last; ++k) {
      counted += p.mass[*k];
      if (counted >= share) return *k;
    }
    return *std::prev(last);
  };
  b.frontParticle = reach(members.begin(), members.end());
  b.rearParticle = reach(members.rbegin(), members.rend());
  b.front = along[b.frontParticle];
  b.rear = along[b.rearParticle];
  return b;
}

template std::optional<SlideBody<2>> slideBody<2>(const ParticleSet<2>&, const std::vector<char>&,
                                                  const Vec<2>&, const Vec<2>&, double);
template std::optional<SlideBody<3>> slideBody<3>(const ParticleSet<3>&, const std::vector<char>&,
                                                  const Vec<3>&, const Vec<3>&, double);

} // namespace sph
