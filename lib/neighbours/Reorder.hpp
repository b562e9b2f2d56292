#pragma once
// Applies a permutation to every field of a particle set without allocating in the time
// loop: one persistent scratch array per element type.
#include "core/ParticleSet.hpp"
#include "materials/Spin.hpp"
#include "neighbours/RoleIndex.hpp"

#include <cstdint>
#include <tuple>
#include <vector>

namespace sph {

template <int Dim>
class Reorder {
public:
  /// Moves particle order[k] to place k, for k in [0, order.size()), in every field.
  void apply(ParticleSet<Dim>& p, const std::vector<std::uint32_t>& order) {
    p.forEachField([&](const char*, auto& field) { permute(field, order); });
  }

  template <class T>
  void permute(std::vector<T>& field, const std::vector<std::uint32_t>& order) {
    auto& tmp = std::get<std::vector<T>>(scratch_);
    const std::size_t n = order.size();
    // The swap below hands the scratch's array to the field: with the field's room (a parallel
    // run's, for its halo), so that the field does not lose it.
    if (tmp.capacity() < field.capacity()) tmp.reserve(field.capacity());
    tmp.resize(field.size());
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k)
      tmp[k] = field[order[k]];
    for (std::size_t k = n; k < field.size(); ++k)
      tmp[k] = field[k]; // halo stays in place
    field.swap(tmp);
  }

  /// permute() for a per-particle field that counts at soil particles alone: their entries
  /// moved through a scratch array of the soil's size (not the particles'), every other entry
  /// of [0, order.size()) written `zero`. soil: the soil list of the new order.
  template <class T>
  void permuteSoilEntries(std::vector<T>& field, const std::vector<std::uint32_t>& order,
                          const SoilIndex& soil, const T& zero) {
    auto& bySoil = std::get<std::vector<T>>(scratch_);
    const std::size_t ns = soil.size(), n = order.size();
    bySoil.resize(ns);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < ns; ++k)
      bySoil[k] = field[order[soil.particle[k]]];
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t k = soil.rank[i];
      field[i] = k == SoilIndex::kNotListed ? zero : bySoil[k];
    }
  }

private:
  std::tuple<std::vector<Vec<Dim>>, std::vector<double>, std::vector<SymTensor>,
             std::vector<std::uint16_t>, std::vector<Role>, std::vector<std::uint64_t>,
             std::vector<Spin>>
      scratch_;
};

} // namespace sph
