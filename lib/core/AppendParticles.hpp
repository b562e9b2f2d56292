#pragma once
// Copies chosen particles of one set onto the end of another, every field of forEachField:
// the split of a case into subdomains and the merge of subdomains back into one set.
#include "core/ParticleSet.hpp"

#include <cstddef>
#include <type_traits>
#include <vector>

namespace sph {

/// Appends particles `members` of `from` (in that order) after `to`'s particles; `to` must have
/// no halo. The material names are `from`'s when `to` has none yet.
template <int Dim>
void appendParticles(ParticleSet<Dim>& to, const ParticleSet<Dim>& from,
                     const std::vector<std::size_t>& members) {
  if (to.materialNames.empty()) to.materialNames = from.materialNames;
  std::vector<const void*> source;
  from.forEachField([&](const char*, const auto& v) { source.push_back(&v); });
  const std::size_t start = to.size();
  to.resize(start + members.size());
  std::size_t f = 0;
  to.forEachField([&](const char*, auto& field) {
    const auto& v = *static_cast<const std::decay_t<decltype(field)>*>(source[f++]);
    for (std::size_t j = 0; j < members.size(); ++j)
      field[start + j] = v[members[j]];
  });
  to.owned = to.size();
}

} // namespace sph
