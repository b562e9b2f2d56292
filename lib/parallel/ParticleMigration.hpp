#pragma once
// The migration of a parallel run at the re-sort (share/docs/parallel.md): the particles that
// left this rank's cells go to the cells' owners with every array of
// solver/CarriedFields.hpp, and those received join the owned ones in the order the serial
// run's array has them (by the cell of the last sort, then as they were), so that the cell
// sort that follows orders a cell's particles as the serial run does.
#include "core/ParticleSet.hpp"
#include "neighbours/CellList.hpp"
#include "neighbours/Reorder.hpp"
#include "parallel/ByteExchange.hpp"
#include "time/Integrator.hpp"

#include <cstdint>
#include <vector>

namespace sph {

/// The particles of [0, n) whose cell another rank owns: i appended to sendTo[owner], in
/// index order; keep[i] = 1 for those that stay. Returns how many leave. moved: when not null,
/// the only particles that may leave, in index order (those that left their cell of the last
/// sort, whose cells this rank owned and still owns when the owners are not new).
template <int Dim>
std::size_t
selectLeavers(const CellList<Dim>& cells, const std::vector<int>& owner, const Vec<Dim>* x,
              std::size_t n, int me, std::vector<std::vector<std::uint32_t>>& sendTo,
              std::vector<std::uint8_t>& keep, const std::vector<std::uint32_t>* moved = nullptr);

/// A stable counting sort by key: order[k] is the index placed at k, keys in [0, keyCount).
/// count: scratch, kept by the caller.
void stableOrderByKey(const std::vector<std::uint32_t>& key, std::size_t keyCount,
                      std::vector<std::uint32_t>& count, std::vector<std::uint32_t>& order);

template <int Dim>
class ParticleMigration {
public:
  using VecD = Vec<Dim>;

  /// Drops the halo, migrates, and leaves p.owned the particles this rank now owns.
  /// destinations, owner: the owner of each cell of destinations (the whole grid when the map
  /// was just built, at the start and at a rebalance; else this rank's window), every owned
  /// particle in one of its cells. key: per owned particle the grid's (global) index of its cell
  /// at the last sort, migrated with the particles and merged by its index in `window` (this
  /// rank's window, which holds the last sort's cell of every particle it keeps or receives).
  /// moved: selectLeavers' (null: every particle is tested). Collective.
  void migrate(ParticleSet<Dim>& p, IntegratorState<Dim>& s, std::vector<VecD>* wallAccel,
               IntegratorType integrator, const CellList<Dim>& destinations,
               const std::vector<int>& owner, const CellList<Dim>& window, int me,
               std::vector<std::uint32_t>& key, const std::vector<std::uint32_t>* moved = nullptr);

  std::size_t sent() const { return sent_; }
  std::size_t received() const { return received_; }

private:
  std::vector<std::vector<std::uint32_t>> sendTo_;
  std::vector<std::uint8_t> keep_;
  std::vector<std::uint32_t> count_, order_, keyScratch_, localKey_;
  Reorder<Dim> reorder_;
  ByteExchange bytes_;
  // The soil's arrays (by soil rank): their own lists, exchange and sort scratch.
  std::vector<std::vector<std::uint32_t>> soilSendTo_;
  std::vector<std::uint32_t> soilOrder_;
  Reorder<Dim> soilReorder_;
  ByteExchange soilBytes_;
  std::size_t sent_ = 0, received_ = 0;
};

extern template std::size_t selectLeavers<2>(const CellList<2>&, const std::vector<int>&,
                                             const Vec<2>*, std::size_t, int,
                                             std::vector<std::vector<std::uint32_t>>&,
                                             std::vector<std::uint8_t>&,
                                             const std::vector<std::uint32_t>*);
extern template std::size_t selectLeavers<3>(const CellList<3>&, const std::vector<int>&,
                                             const Vec<3>*, std::size_t, int,
                                             std::vector<std::vector<std::uint32_t>>&,
                                             std::vector<std::uint8_t>&,
                                             const std::vector<std::uint32_t>*);
extern template class ParticleMigration<2>;
extern template class ParticleMigration<3>;

} // namespace sph
