#pragma once
// Cell-linked list with cells of one kernel support, rebuilt every step by a counting sort;
// the particle arrays are then reordered by cell, so that a particle's neighbours are a few
// contiguous index ranges (3 in 2D, 9 in 3D) and the pair loops stream through memory.
#include "core/Error.hpp"
#include "core/Inline.hpp"
#include "core/Types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <type_traits>
#include <vector>

namespace sph {

/// Whether a neighbour loop is compiled for a grid with a halo (a parallel run's), without one
/// (a serial run's), or asks the grid (CellList::forEachNeighbourRange).
enum class HaloMode { Ask, Without, With };

template <int Dim>
class CellList {
public:
  using VecD = Vec<Dim>;

  /// A grid over [lo, hi] with cells no smaller than `cellSize`, padded by one empty ring of
  /// cells so that the neighbour ranges of a boundary cell stay inside the grid. Its window is
  /// the whole grid (a serial run's).
  void setup(const VecD& lo, const VecD& hi, double cellSize) {
    lo_ = lo;
    hi_ = hi;
    std::size_t total = 1;
    for (int d = 0; d < Dim; ++d) {
      const double extent = std::max(hi[d] - lo[d], cellSize);
      const int n = std::max(1, static_cast<int>(std::floor(extent / cellSize)));
      invCell_[d] = n / extent;
      gridDims_[d] = n + 2;
      total *= static_cast<std::size_t>(gridDims_[d]);
    }
    if (total > (std::size_t{1} << 31))
      throw InputError("the domain holds too many cells (" + std::to_string(total) +
                       "): check domain { min; max; } against the particle spacing");
    setWindow(std::array<int, Dim>{}, gridDims_);
  }

  /// A parallel rank's window (share/docs/parallel.md, "The grid"): the box of the grid's cells
  /// [first, first + count) per axis (the grid's cell coordinates, the padding ring's being 0),
  /// clipped to the grid. The list then holds these cells alone: cellOf, the ranges and the
  /// halo are the window's, by a local index (x fastest, then y, then z, over the box) that
  /// orders cells as the grid's index does; globalCell and localCell convert, and inside()
  /// stays the domain's. The particles sorted must lie in it. Frees the previous window's
  /// arrays; the next build() allocates the new one's.
  void setWindow(const std::array<int, Dim>& first, const std::array<int, Dim>& count) {
    cellTotal_ = 1;
    base_ = 0;
    for (int d = Dim - 1; d >= 0; --d) {
      first_[d] = std::clamp(first[d], 0, gridDims_[d]);
      dims_[d] = std::clamp(first[d] + count[d], 0, gridDims_[d]) - first_[d];
      dims_[d] = std::max(dims_[d], 0);
      cellTotal_ *= static_cast<std::size_t>(dims_[d]);
      base_ = base_ * static_cast<std::uint32_t>(dims_[d]) + static_cast<std::uint32_t>(first_[d]);
    }
    std::vector<std::uint32_t>().swap(cellStart_);
    std::vector<std::uint32_t>().swap(haloStart_);
    std::vector<std::uint8_t>().swap(haloBlock_);
    halo_ = false;
  }

  /// The window's cells (the whole grid's unless setWindow made it smaller).
  std::size_t cellCount() const { return cellTotal_; }
  /// The grid's cells, the padding ring included.
  std::size_t globalCellCount() const {
    std::size_t total = 1;
    for (int d = 0; d < Dim; ++d)
      total *= static_cast<std::size_t>(gridDims_[d]);
    return total;
  }

  /// True when x lies inside the domain [lo, hi].
  bool inside(const VecD& x) const {
    for (int d = 0; d < Dim; ++d)
      if (!(x[d] >= lo_[d] && x[d] <= hi_[d])) return false; // also false for NaN
    return true;
  }

  /// The window's index of the cell x lies in (x in the window).
  std::uint32_t cellOf(const VecD& x) const {
    // Horner over the window's axes with the grid's cell coordinates, less the window's first
    // cell's index (base_): the window's coordinates, exact in unsigned arithmetic.
    std::uint32_t c = 0;
    for (int d = Dim - 1; d >= 0; --d)
      c = c * static_cast<std::uint32_t>(dims_[d]) + static_cast<std::uint32_t>(gridCoord(x, d));
    return c - base_;
  }
  /// The grid's index of the cell x lies in: the one that crosses ranks (a migrated particle's
  /// key, a rebalance's cells).
  std::uint32_t globalCellOf(const VecD& x) const {
    std::uint32_t c = 0;
    for (int d = Dim - 1; d >= 0; --d)
      c = c * static_cast<std::uint32_t>(gridDims_[d]) +
          static_cast<std::uint32_t>(gridCoord(x, d));
    return c;
  }
  /// The grid's index of the window's cell c.
  std::uint32_t globalCell(std::uint32_t c) const {
    std::array<int, Dim> k;
    for (int d = 0; d < Dim; ++d) {
      k[d] = first_[d] + static_cast<int>(c % static_cast<std::uint32_t>(dims_[d]));
      c /= static_cast<std::uint32_t>(dims_[d]);
    }
    return indexOf(k, gridDims_);
  }
  static constexpr std::uint32_t kNoCell = UINT32_MAX;
  /// The window's index of the grid's cell g, kNoCell when the window does not hold it.
  std::uint32_t localCell(std::uint32_t g) const {
    std::array<int, Dim> k;
    for (int d = 0; d < Dim; ++d) {
      k[d] = static_cast<int>(g % static_cast<std::uint32_t>(gridDims_[d])) - first_[d];
      g /= static_cast<std::uint32_t>(gridDims_[d]);
      if (k[d] < 0 || k[d] >= dims_[d]) return kNoCell;
    }
    return indexOf(k, dims_);
  }
  /// Whether x lies in the grid's cell g or in one of the 3^Dim around it (a particle that
  /// moved less than a cell since it was sorted into g).
  bool withinACellOf(const VecD& x, std::uint32_t g) const {
    for (int d = 0; d < Dim; ++d) {
      const int k = static_cast<int>(g % static_cast<std::uint32_t>(gridDims_[d]));
      g /= static_cast<std::uint32_t>(gridDims_[d]);
      if (std::abs(gridCoord(x, d) - k) > 1) return false;
    }
    return true;
  }
  /// Whether the cell x lies in is the window's (x inside the domain).
  bool inWindow(const VecD& x) const {
    for (int d = 0; d < Dim; ++d) {
      const int k = gridCoord(x, d) - first_[d];
      if (k < 0 || k >= dims_[d]) return false;
    }
    return true;
  }

  /// Counting sort of particles [0, n) by cell: order[k] is the old index of the particle
  /// placed at k. Returns n when all lie inside the domain, else the first index outside.
  std::size_t build(const std::vector<VecD>& x, std::size_t n, std::vector<std::uint32_t>& order) {
    if (cellStart_.size() != cellTotal_ + 1) cellStart_.assign(cellTotal_ + 1, 0); // once a window
    cellOfParticle_.resize(n);
    order.resize(n);
    // The cell of each particle in parallel (the costly part: a multiply and a conversion per
    // axis); the counting and the scatter stay serial, two memory operations a particle.
    std::size_t outside = n;
#pragma omp parallel for schedule(static) reduction(min : outside)
    for (std::size_t i = 0; i < n; ++i) {
      if (!inside(x[i])) {
        outside = std::min(outside, i);
        cellOfParticle_[i] = 0;
        continue;
      }
      cellOfParticle_[i] = cellOf(x[i]);
    }
    if (outside != n) return outside;
    // cellStart_[c] counts cell c, then (prefix sum) holds its end; the scatter runs backwards
    // and leaves it at the cell's start, so the grid needs no second cursor array. Within a
    // cell the particles keep their index order. The sentinel cellStart_[cellCount()] ends at n.
    std::fill(cellStart_.begin(), cellStart_.end(), 0u);
    for (std::size_t i = 0; i < n; ++i)
      ++cellStart_[cellOfParticle_[i]];
    for (std::size_t c = 1; c < cellStart_.size(); ++c)
      cellStart_[c] += cellStart_[c - 1];
    for (std::size_t i = n; i-- > 0;)
      order[--cellStart_[cellOfParticle_[i]]] = static_cast<std::uint32_t>(i);
    return n;
  }

  /// The halo of a parallel run (share/docs/parallel.md): particles [base, base + count),
  /// copies of whole cells of other ranks, sorted by cell apart from the owned ones, so that
  /// a cell's particles are either owned or halo. slot[k] is the index that item k of x
  /// takes (a stable counting sort: a cell's copies keep their sender's order).
  void buildHalo(const VecD* x, std::size_t count, std::size_t base,
                 std::vector<std::uint32_t>& slot) {
    haloStart_.assign(cellStart_.size(), 0u);
    halo_ = true;
    haloCell_.resize(count);
    slot.resize(count);
    for (std::size_t k = 0; k < count; ++k)
      ++haloStart_[haloCell_[k] = cellOf(x[k])];
    haloStart_[0] += static_cast<std::uint32_t>(base);
    for (std::size_t c = 1; c < haloStart_.size(); ++c)
      haloStart_[c] += haloStart_[c - 1];
    for (std::size_t k = count; k-- > 0;)
      slot[k] = --haloStart_[haloCell_[k]];
    markHaloBlocks();
  }
  /// Whether the 3^Dim block of the window's cell c holds halo copies (after buildHalo): the
  /// neighbour ranges of a block without any are the serial run's rows.
  bool blockHoldsHalo(std::uint32_t c) const {
    return haloBlock_[c] != 0;
  }
  /// Back to a grid of owned particles only (the serial run's).
  void clearHalo() {
    haloStart_.clear();
    halo_ = false;
  }
  bool hasHalo() const {
    return halo_;
  }
  /// f(std::integral_constant<HaloMode, Without or With>) as the grid has no halo or one.
  template <class F>
  decltype(auto) withHaloMode(F&& f) const {
    if (halo_) return f(std::integral_constant<HaloMode, HaloMode::With>{});
    return f(std::integral_constant<HaloMode, HaloMode::Without>{});
  }

  /// Calls f(begin, end) for each contiguous index range of the cells around x (sorted
  /// arrays). Valid after build() and the reordering by its `order`. With a halo, cell by
  /// cell, the owned or the halo range, so that the neighbours come in the order of the
  /// serial run's single sorted array.
  /// Mode: the grid's halo asked at each call (Ask), or known when the loop is compiled (a pass
  /// that runs long compiles both and picks once: withHaloMode), so that a serial run's pair
  /// loop has no halo test.
  template <HaloMode Mode = HaloMode::Ask, class F>
  SPH_ALWAYS_INLINE void forEachNeighbourRange(const VecD& x, F&& f) const {
    const std::uint32_t c = cellOf(x);
    // A block of owned cells alone (most of a rank's, all but the cells by other ranks') takes
    // the rows below: the same particles in the same order as haloRanges gives.
    if ((Mode == HaloMode::Ask ? halo_ : Mode == HaloMode::With) && haloBlock_[c]) [[unlikely]] {
      // The ranges first, out of line, then f inline: f's captures stay out of memory.
      std::array<std::uint32_t, 2 * kBlockCells> range;
      const int n = haloRanges(c, range);
      for (int q = 0; q < n; q += 2)
        f(range[static_cast<std::size_t>(q)], range[static_cast<std::size_t>(q) + 1]);
      return;
    }
    if constexpr (Dim == 2) {
      const std::uint32_t nx = static_cast<std::uint32_t>(dims_[0]);
      for (std::uint32_t row = c - nx - 1; row <= c + nx - 1; row += nx)
        f(cellStart_[row], cellStart_[row + 3]);
    } else {
      const std::uint32_t nx = static_cast<std::uint32_t>(dims_[0]);
      const std::uint32_t nxy = nx * static_cast<std::uint32_t>(dims_[1]);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy) {
          const std::uint32_t row = c + dz * nxy + dy * nx - 1;
          f(cellStart_[row], cellStart_[row + 3]);
        }
    }
  }

  static constexpr int kBlockCells = Dim == 2 ? 9 : 27;

  /// The ranges of forEachNeighbourRange with a halo into range (begin, end pairs), their
  /// count times 2: each cell's one non-empty range, those that follow on in memory joined
  /// (the same particles in the same order, fewer calls). Out of line, so that the serial
  /// run's loops keep their code.
  [[gnu::noinline]] int haloRanges(std::uint32_t c,
                                   std::array<std::uint32_t, 2 * kBlockCells>& range) const {
    int n = 0;
    std::uint32_t b = 0, e = 0;
    forEachNeighbourCell(c, [&](std::uint32_t cell) {
      std::uint32_t cb = cellStart_[cell], ce = cellStart_[cell + 1];
      if (ce == cb) {
        cb = haloStart_[cell];
        ce = haloStart_[cell + 1];
        if (ce == cb) return;
      }
      if (cb != e) {
        if (e > b) {
          range[static_cast<std::size_t>(n++)] = b;
          range[static_cast<std::size_t>(n++)] = e;
        }
        b = cb;
      }
      e = ce;
    });
    if (e > b) {
      range[static_cast<std::size_t>(n++)] = b;
      range[static_cast<std::size_t>(n++)] = e;
    }
    return n;
  }

  /// Calls f(c, begin, end) for each cell c of the window holding sorted particles [begin, end)
  /// (after build() and the reordering by its `order`), in cell order: the sort's cell of each
  /// particle without a cellOf per particle.
  template <class F>
  void forEachOccupiedCell(F&& f) const {
    for (std::uint32_t c = 0; c < cellTotal_; ++c)
      if (cellStart_[c] != cellStart_[c + 1]) f(c, cellStart_[c], cellStart_[c + 1]);
  }

  /// Calls g(cell) for the 3^Dim cells around cell c (c itself included), in index order.
  template <class G>
  void forEachNeighbourCell(std::uint32_t c, G&& g) const {
    const std::uint32_t nx = static_cast<std::uint32_t>(dims_[0]);
    const std::uint32_t nxy = Dim == 3 ? nx * static_cast<std::uint32_t>(dims_[1]) : 0;
    for (int dz = Dim == 3 ? -1 : 0; dz <= (Dim == 3 ? 1 : 0); ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const std::uint32_t row = c + dz * nxy + dy * nx - 1;
        for (std::uint32_t k = 0; k < 3; ++k)
          g(row + k);
      }
  }

  /// The window's cells per axis (cellOf's index is x + dims[0] (y + ...)); the grid's
  /// (padding ring included) and the window's first cell in its coordinates.
  const std::array<int, Dim>& dims() const {
    return dims_;
  }
  const std::array<int, Dim>& gridDims() const {
    return gridDims_;
  }
  const std::array<int, Dim>& windowFirst() const {
    return first_;
  }
  /// The centre of the window's cell c (an index of cellOf): the domain decomposition's point
  /// of a cell, the grid's cell's to the bit.
  VecD centre(std::uint32_t c) const {
    VecD x;
    for (int d = 0; d < Dim; ++d) {
      const auto k = first_[d] + static_cast<int>(c % static_cast<std::uint32_t>(dims_[d]));
      c /= static_cast<std::uint32_t>(dims_[d]);
      x[d] = lo_[d] + (k - 0.5) / invCell_[d];
    }
    return x;
  }

  const VecD& lo() const {
    return lo_;
  }
  const VecD& hi() const {
    return hi_;
  }

private:
  /// The grid's cell coordinate of x along d (x == hi falls into the last inner cell).
  SPH_ALWAYS_INLINE int gridCoord(const VecD& x, int d) const {
    const int k = 1 + static_cast<int>((x[d] - lo_[d]) * invCell_[d]);
    return std::min(k, gridDims_[d] - 2);
  }
  /// haloBlock_ per window cell: 1 when a cell of its 3^Dim block holds halo copies, or when
  /// the block leaves the window (the window's outer layer, which holds no particle that
  /// queries: the halo's cells are those next to the owned). A row of three cells holds the
  /// halo's range [haloStart_[row], haloStart_[row + 3]).
  void markHaloBlocks() {
    haloBlock_.assign(cellTotal_, 1);
    const std::uint32_t nx = static_cast<std::uint32_t>(dims_[0]);
    const std::uint32_t nxy = Dim == 3 ? nx * static_cast<std::uint32_t>(dims_[1]) : 0;
    std::array<int, Dim> k{};
    for (std::uint32_t c = 0; c < cellTotal_; ++c) {
      bool inner = true;
      for (int d = 0; d < Dim; ++d)
        inner = inner && k[d] > 0 && k[d] + 1 < dims_[d];
      if (inner) {
        bool holds = false;
        for (int dz = Dim == 3 ? -1 : 0; dz <= (Dim == 3 ? 1 : 0) && !holds; ++dz)
          for (int dy = -1; dy <= 1; ++dy) {
            const std::uint32_t row = c + dz * nxy + dy * nx - 1;
            holds = holds || haloStart_[row + 3] != haloStart_[row];
          }
        haloBlock_[c] = holds ? 1 : 0;
      }
      for (int d = 0; d < Dim && ++k[d] == dims_[d]; ++d) // the next cell's coordinates
        k[d] = 0;
    }
  }
  static std::uint32_t indexOf(const std::array<int, Dim>& k, const std::array<int, Dim>& dims) {
    std::uint32_t c = 0;
    for (int d = Dim - 1; d >= 0; --d)
      c = c * static_cast<std::uint32_t>(dims[d]) + static_cast<std::uint32_t>(k[d]);
    return c;
  }

  VecD lo_ = VecD::Zero(), hi_ = VecD::Zero();
  std::array<double, Dim> invCell_{};
  std::array<int, Dim> gridDims_{};       // the grid's cells per axis, the padding ring included
  std::array<int, Dim> first_{}, dims_{}; // the window: its first cell and cells per axis
  std::size_t cellTotal_ = 0;             // the window's cells
  std::uint32_t base_ = 0;                // the window's first cell in cellOf's Horner sum
  std::vector<std::uint32_t> cellStart_, cellOfParticle_;
  std::vector<std::uint32_t> haloStart_, haloCell_; // empty: no halo (a serial run)
  std::vector<std::uint8_t> haloBlock_;             // per cell with a halo: markHaloBlocks
  bool halo_ = false;
};

} // namespace sph
