#pragma once
// The 3^Dim block of cells around a cell of a box of cells (the whole grid, or a rank's window),
// by the box's own index (x fastest, then y, then z): the owner map's growth and the claims
// walk it (CellOwners, CellClaims).
#include <array>
#include <cstdint>

namespace sph {

/// The coordinates in a box of `dims` cells per axis of its cell c.
template <int Dim>
std::array<int, Dim> cellCoords(const std::array<int, Dim>& dims, std::uint32_t c) {
  std::array<int, Dim> k;
  for (int d = 0; d < Dim; ++d) {
    k[d] = static_cast<int>(c % static_cast<std::uint32_t>(dims[d]));
    c /= static_cast<std::uint32_t>(dims[d]);
  }
  return k;
}

/// f(n) for each cell n of the 3^Dim block around the cell of coordinates k, clipped to the box.
template <int Dim, class F>
void forEachCellOfBlock(const std::array<int, Dim>& dims, const std::array<int, Dim>& k, F&& f) {
  for (int b = 0; b < (Dim == 2 ? 9 : 27); ++b) {
    int code = b;
    std::uint32_t n = 0, stride = 1;
    bool inside = true;
    for (int d = 0; d < Dim; ++d) {
      const int kd = k[d] + code % 3 - 1;
      code /= 3;
      inside = inside && kd >= 0 && kd < dims[d];
      n += static_cast<std::uint32_t>(kd) * stride;
      stride *= static_cast<std::uint32_t>(dims[d]);
    }
    if (inside) f(n);
  }
}

} // namespace sph
