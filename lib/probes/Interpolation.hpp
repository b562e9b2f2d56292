#pragma once
// Kernel sums and Shepard interpolation at arbitrary points, over a chosen subset of a run's
// particles. The run's particles are const (and sorted by the solver's own cell list), so the
// subset gets its own cell list and a local copy of positions and volumes sorted by cell:
// one O(N) counting sort per sample, then each query touches only the cells around it. A
// query visits its neighbours in the order of their index, not of the cells: its sums are
// then a function of the particles within the support, in the array's order, whatever else
// the array holds, so a parallel run's probes, sampled over the particles they select
// (solver/ParticleSelection.hpp), add what the serial run's add, in its order.
#include "core/ParticleSet.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/CellList.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace sph {

template <int Dim>
class KernelInterpolator {
public:
  using VecD = Vec<Dim>;

  /// Indexes particles [0, p.owned) for which `select(i)` holds. V_j = m_j / rho_j.
  KernelInterpolator(const ParticleSet<Dim>& p, const std::function<bool(std::size_t)>& select,
                     double h, KernelType kernel);

  /// The distance beyond which a particle adds nothing to a query at x: the support 2h, with
  /// a margin for the rounding of a box test against x +- reach (ParticleSelection).
  static double reach(double h) { return 2.0 * h * (1.0 + 1e-6); }

  std::size_t size() const { return index_.size(); }
  double h() const { return h_; }
  /// Bounding box of the selected particles (lo > hi when none is selected).
  const VecD& lo() const { return lo_; }
  const VecD& hi() const { return hi_; }

  /// sum_j V_j W(|x - x_j|, h): about 1 inside the subset, 0 away from it, 1/2 on a flat
  /// boundary (half the kernel support filled).
  double kernelSum(const VecD& x) const;
  /// Whether the kernel sum at x, summed exactly and rounded once (ExactSum.hpp), exceeds
  /// `threshold`: the same answer whatever the order of the terms, so over a rank's particles
  /// and its neighbours' copies (RunReduction::withNearby) as over the serial run's array.
  bool kernelSumExceeds(const VecD& x, double threshold) const;

  /// Calls f(j, V_j W_j) for each selected particle j (index into the ParticleSet) within the
  /// kernel support of x, in increasing j (so results are reproducible to the bit, and do not
  /// depend on the cells). One thread at a time: f must not query this interpolator.
  template <class F>
  void forEachNeighbour(const VecD& x, F&& f) const {
    if (index_.empty() || !nearBox(x)) return;
    const VecD q = x.cwiseMax(lo_).cwiseMin(hi_); // a point outside maps to the nearest cell
    hits_.clear();
    withKernel<Dim>(kernel_, h_, [&](const auto& K) {
      const double r2max = K.support() * K.support();
      cells_.forEachNeighbourRange(q, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t k = b; k < e; ++k) {
          const double r2 = (x - pos_[k]).squaredNorm();
          if (r2 < r2max) hits_.emplace_back(index_[k], vol_[k] * K.W(std::sqrt(r2)));
        }
      });
    });
    std::sort(hits_.begin(), hits_.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [j, vw] : hits_)
      f(static_cast<std::size_t>(j), vw);
  }

private:
  bool nearBox(const VecD& x) const;

  double h_;
  KernelType kernel_;
  VecD lo_, hi_;
  CellList<Dim> cells_;
  std::vector<VecD> pos_;                                      // sorted by cell
  std::vector<double> vol_;                                    // sorted by cell
  std::vector<std::uint32_t> index_;                           // sorted position -> particle index
  mutable std::vector<std::pair<std::uint32_t, double>> hits_; // a query's neighbours, kept
};

extern template class KernelInterpolator<2>;
extern template class KernelInterpolator<3>;

} // namespace sph
