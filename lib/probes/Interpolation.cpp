#include "probes/Interpolation.hpp"

#include "probes/ExactSum.hpp"

#include <cmath>
#include <limits>

namespace sph {

template <int Dim>
KernelInterpolator<Dim>::KernelInterpolator(const ParticleSet<Dim>& p,
                                            const std::function<bool(std::size_t)>& select,
                                            double h, KernelType kernel)
    : h_(h), kernel_(kernel) {
  lo_.setConstant(std::numeric_limits<double>::infinity());
  hi_.setConstant(-std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> chosen;
  chosen.reserve(p.owned);
  for (std::size_t i = 0; i < p.owned; ++i) {
    if (!select(i) || !p.position[i].allFinite()) continue;
    chosen.push_back(static_cast<std::uint32_t>(i));
    lo_ = lo_.cwiseMin(p.position[i]);
    hi_ = hi_.cwiseMax(p.position[i]);
  }
  if (chosen.empty()) return;

  // Cells of one support, coarser when the subset is sparse in a large box, so that the grid
  // never holds many more cells than particles.
  const double support = 2.0 * h;
  double cell = support;
  const double limit = 4.0 * static_cast<double>(chosen.size()) + 1024.0;
  for (;;) {
    double cells = 1;
    for (int d = 0; d < Dim; ++d)
      cells *= std::max(1.0, std::floor(std::max(hi_[d] - lo_[d], cell) / cell)) + 2.0;
    if (cells <= limit) break;
    cell *= 2.0;
  }
  cells_.setup(lo_, hi_, cell);

  // pos_ holds the chosen positions in selection order for the sort, then in cell order (read
  // again from p): no second copy of the positions.
  pos_.resize(chosen.size());
  for (std::size_t k = 0; k < chosen.size(); ++k)
    pos_[k] = p.position[chosen[k]];
  std::vector<std::uint32_t> order;
  cells_.build(pos_, pos_.size(), order);
  vol_.resize(pos_.size());
  index_.resize(pos_.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::uint32_t i = chosen[order[k]];
    pos_[k] = p.position[i];
    vol_[k] = p.mass[i] / p.density[i];
    index_[k] = i;
  }
}

template <int Dim>
bool KernelInterpolator<Dim>::nearBox(const VecD& x) const {
  const double s = 2.0 * h_;
  for (int d = 0; d < Dim; ++d)
    if (!(x[d] >= lo_[d] - s && x[d] <= hi_[d] + s)) return false; // also false for NaN
  return true;
}

template <int Dim>
double KernelInterpolator<Dim>::kernelSum(const VecD& x) const {
  double sum = 0;
  forEachNeighbour(x, [&](std::size_t, double vw) { sum += vw; });
  return sum;
}

template <int Dim>
bool KernelInterpolator<Dim>::kernelSumExceeds(const VecD& x, double threshold) const {
  double sum = 0, magnitude = 0;
  std::size_t n = 0;
  forEachNeighbour(x, [&](std::size_t, double vw) {
    sum += vw;
    magnitude += std::abs(vw);
    ++n;
  });
  // Summed in order, n terms err by at most (n - 1) u sum|t_k|, u = 2^-53 (Higham 2002,
  // Accuracy and Stability of Numerical Algorithms, eq. 4.4). The bound, twice that, exceeds
  // the error by more than an ulp of a positive threshold below the sum: a double sum further
  // than it from the threshold has the exact sum, rounded, on its side; nearer (about 1e-14
  // for a sum near 1/2 of a few dozen terms), the exact sum decides.
  const double bound = static_cast<double>(n + 1) * 0x1p-52 * magnitude;
  if (std::abs(sum - threshold) > bound) return sum > threshold;
  ExactSum exact;
  forEachNeighbour(x, [&](std::size_t, double vw) { exact.add(vw); });
  return exact.value() > threshold;
}

template class KernelInterpolator<2>;
template class KernelInterpolator<3>;

} // namespace sph
