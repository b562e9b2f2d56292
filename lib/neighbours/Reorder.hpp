#pragma once
// Applies a permutation to every field of a particle set without allocating in the time
// loop: one persistent scratch array per element type.
#include "core/ParticleSet.hpp"
#include "materials/Spin.hpp"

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
    tmp.resize(field.size());
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k)
      tmp[k] = field[order[k]];
    for (std::size_t k = n; k < field.size(); ++k)
      tmp[k] = field[k]; // halo stays in place
    field.swap(tmp);
  }

  /// permute() for a field that is `zero` at every particle whose role fails keep(role): their
  /// entries are written zero instead of gathered (the soil's fields are 5 % of the particles
  /// in a landslide case, and would otherwise cost the sort as much as the water's). role: in
  /// the new order.
  template <class T, class Keep>
  void permuteWhere(std::vector<T>& field, const std::vector<std::uint32_t>& order,
                    const std::vector<Role>& role, const T& zero, Keep keep) {
    auto& tmp = std::get<std::vector<T>>(scratch_);
    const std::size_t n = order.size();
    tmp.resize(field.size());
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k)
      tmp[k] = keep(role[k]) ? field[order[k]] : zero;
    for (std::size_t k = n; k < field.size(); ++k)
      tmp[k] = field[k]; // halo stays in place
    field.swap(tmp);
  }

  template <class T>
  void permuteSoil(std::vector<T>& field, const std::vector<std::uint32_t>& order,
                   const std::vector<Role>& role, const T& zero) {
    permuteWhere(field, order, role, zero, [](Role r) { return r == Role::Soil; });
  }

private:
  std::tuple<std::vector<Vec<Dim>>, std::vector<double>, std::vector<SymTensor>,
             std::vector<std::uint16_t>, std::vector<Role>, std::vector<std::uint64_t>,
             std::vector<Spin>>
      scratch_;
};

} // namespace sph
