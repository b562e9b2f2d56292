#pragma once
// The kernels' gradient F(r) = (dW/dr)/r of two pairs at once, one per SSE2 lane, with the
// scalar F's operations in its order (the same bits): the two-wide water pairs'
// (physics/WaterPairsTwoWide.hpp). The branches of the scalar F are lane masks.
#include "core/Inline.hpp"
#include "kernels/CubicSpline.hpp"
#include "kernels/WendlandC2.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#define SPH_KERNEL_TWO_WIDE 1
#endif

namespace sph {

/// A kernel without a two-wide F.
template <class Kernel>
struct KernelTwoWide {
  static constexpr bool available = false;
};

#if defined(SPH_KERNEL_TWO_WIDE)

/// mask ? ifTrue : otherwise, lane by lane.
SPH_ALWAYS_INLINE inline __m128d selectLanes(__m128d mask, __m128d ifTrue, __m128d otherwise) {
  return _mm_or_pd(_mm_and_pd(mask, ifTrue), _mm_andnot_pd(mask, otherwise));
}

/// Wendland C2: F = s (1 - q/2)^3, s = -5 alpha / h^2; 0 from q = r/h >= 2 on.
template <int Dim>
struct KernelTwoWide<WendlandC2<Dim>> {
  static constexpr bool available = true;
  __m128d invH, scale;
  explicit KernelTwoWide(const WendlandC2<Dim>& k)
      : invH(_mm_set1_pd(k.invH)), scale(_mm_set1_pd(k.gradientScale)) {}
  /// F of the pairs at r^2 = r2 (lanes 0 and 1).
  SPH_ALWAYS_INLINE __m128d F(__m128d r2) const {
    const __m128d q = _mm_mul_pd(_mm_sqrt_pd(r2), invH);
    const __m128d t = _mm_sub_pd(_mm_set1_pd(1.0), _mm_mul_pd(_mm_set1_pd(0.5), q));
    return _mm_andnot_pd(_mm_cmpge_pd(q, _mm_set1_pd(2.0)),
                         _mm_mul_pd(_mm_mul_pd(_mm_mul_pd(scale, t), t), t));
  }
};

/// Cubic spline: F = s (-3 + 9/4 q) for q < 1, -(3/4) s (2 - q)^2 / q for q < 2, else 0,
/// s = sigma / h^2; -(3/4) s once per kernel, as the scalar F's first product.
template <int Dim>
struct KernelTwoWide<CubicSpline<Dim>> {
  static constexpr bool available = true;
  __m128d invH, scale, outerScale;
  explicit KernelTwoWide(const CubicSpline<Dim>& k)
      : invH(_mm_set1_pd(k.invH)), scale(_mm_set1_pd(k.gradientScale)),
        outerScale(_mm_set1_pd(-k.gradientScale * 0.75)) {}
  SPH_ALWAYS_INLINE __m128d F(__m128d r2) const {
    const __m128d q = _mm_mul_pd(_mm_sqrt_pd(r2), invH);
    const __m128d inner =
        _mm_mul_pd(scale, _mm_add_pd(_mm_set1_pd(-3.0), _mm_mul_pd(_mm_set1_pd(2.25), q)));
    const __m128d t = _mm_sub_pd(_mm_set1_pd(2.0), q);
    const __m128d outer = _mm_div_pd(_mm_mul_pd(_mm_mul_pd(outerScale, t), t), q);
    return _mm_and_pd(_mm_cmplt_pd(q, _mm_set1_pd(2.0)),
                      selectLanes(_mm_cmplt_pd(q, _mm_set1_pd(1.0)), inner, outer));
  }
};

#endif

} // namespace sph
