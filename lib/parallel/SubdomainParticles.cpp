#include "parallel/SubdomainParticles.hpp"

#include "core/AppendParticles.hpp"
#include "core/Error.hpp"

#include <string>

namespace sph {

template <int Dim>
std::vector<ParticleSet<Dim>> splitByOwner(const ParticleSet<Dim>& p, const std::vector<int>& owner,
                                           int parts) {
  if (owner.size() != p.owned)
    throw RunError("splitByOwner: " + std::to_string(owner.size()) + " owners for " +
                   std::to_string(p.owned) + " particles");
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(parts));
  for (std::size_t i = 0; i < owner.size(); ++i) {
    if (owner[i] < 0 || owner[i] >= parts)
      throw RunError("splitByOwner: subdomain " + std::to_string(owner[i]) + " outside [0, " +
                     std::to_string(parts) + ")");
    members[static_cast<std::size_t>(owner[i])].push_back(i);
  }
  std::vector<ParticleSet<Dim>> sets(members.size());
  for (std::size_t k = 0; k < members.size(); ++k) {
    sets[k].materialNames = p.materialNames; // also for an empty subdomain
    appendParticles(sets[k], p, members[k]);
  }
  return sets;
}

template std::vector<ParticleSet<2>> splitByOwner<2>(const ParticleSet<2>&, const std::vector<int>&,
                                                     int);
template std::vector<ParticleSet<3>> splitByOwner<3>(const ParticleSet<3>&, const std::vector<int>&,
                                                     int);

} // namespace sph
