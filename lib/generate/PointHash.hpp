#pragma once
// A spatial hash of points, for sphGenerate's "closer than dp/2" tests (the walls' spacing,
// generate/ParticleGenerator.cpp; where moving walls come to rest, generate/MovingWallRest.cpp).
#include "core/Types.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace sph {

/// Spatial hash of points with cells of size `cell`, for the "closer than dp/2" tests.
template <int Dim>
class PointHash {
public:
  explicit PointHash(double cell) : cell_(cell) {}
  void insert(const Vec<Dim>& p) { map_[key(p)].push_back(p); }
  bool anyWithin(const Vec<Dim>& p, double r) const {
    const auto c = cellOf(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = (Dim == 3 ? -1 : 0); dz <= (Dim == 3 ? 1 : 0); ++dz) {
          const auto it = map_.find(pack(c[0] + dx, c[1] + dy, Dim == 3 ? c[2] + dz : 0));
          if (it == map_.end()) continue;
          for (const Vec<Dim>& q : it->second)
            if ((q - p).squaredNorm() < r * r) return true;
        }
    return false;
  }

private:
  std::array<std::int64_t, 3> cellOf(const Vec<Dim>& p) const {
    std::array<std::int64_t, 3> c{0, 0, 0};
    for (int k = 0; k < Dim; ++k)
      c[k] = static_cast<std::int64_t>(std::floor(p[k] / cell_));
    return c;
  }
  static std::uint64_t pack(std::int64_t a, std::int64_t b, std::int64_t c) {
    return (std::uint64_t(a) & 0x1FFFFF) | (std::uint64_t(b) & 0x1FFFFF) << 21 |
           (std::uint64_t(c) & 0x1FFFFF) << 42;
  }
  std::uint64_t key(const Vec<Dim>& p) const {
    const auto c = cellOf(p);
    return pack(c[0], c[1], c[2]);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<Vec<Dim>>> map_;
};

} // namespace sph
