#include "parallel/WallsBesideFluid.hpp"

#include "neighbours/RangeCounts.hpp"

#include <algorithm>

namespace sph {

template <int Dim>
std::vector<std::uint8_t> fluidInBlocks(const CellList<Dim>& grid,
                                        const std::vector<std::uint32_t>& cell,
                                        const std::vector<std::uint8_t>& holdsFluid) {
  std::vector<std::uint8_t> near(cell.size(), 0);
  for (std::size_t k = 0; k < cell.size(); ++k) {
    bool fluid = holdsFluid[k] != 0;
    // An occupied cell is inside the domain, so its block lies in the grid (the padding ring).
    if (!fluid)
      grid.forEachNeighbourCell(cell[k], [&](std::uint32_t g) {
        if (fluid) return;
        const auto it = std::lower_bound(cell.begin(), cell.end(), g);
        fluid =
            it != cell.end() && *it == g && holdsFluid[static_cast<std::size_t>(it - cell.begin())];
      });
    near[k] = fluid ? 1 : 0;
  }
  return near;
}

template <int Dim>
void fluidNearOwned(const CellList<Dim>& sorted, const std::vector<Role>& role,
                    const std::vector<std::uint32_t>& cellOfParticle,
                    std::vector<std::uint32_t>& fluidBefore, std::vector<std::uint8_t>& near) {
  // The wall pass's test: a range holds fluid when the fluid counted before its ends differs.
  countBefore(
      role.size(), [&](std::size_t k) { return role[k] != Role::Wall; }, fluidBefore);
  const std::size_t n = cellOfParticle.size();
  near.resize(n);
  // The owned particles are sorted by cell: one block a cell.
  for (std::size_t i = 0; i < n;) {
    const std::uint32_t g = cellOfParticle[i];
    bool fluid = false;
    sorted.forEachNeighbourRange(sorted.centre(sorted.localCell(g)),
                                 [&](std::uint32_t begin, std::uint32_t end) {
                                   fluid = fluid || fluidBefore[end] != fluidBefore[begin];
                                 });
    for (; i < n && cellOfParticle[i] == g; ++i)
      near[i] = fluid ? 1 : 0;
  }
}

template std::vector<std::uint8_t> fluidInBlocks<2>(const CellList<2>&,
                                                    const std::vector<std::uint32_t>&,
                                                    const std::vector<std::uint8_t>&);
template std::vector<std::uint8_t> fluidInBlocks<3>(const CellList<3>&,
                                                    const std::vector<std::uint32_t>&,
                                                    const std::vector<std::uint8_t>&);
template void fluidNearOwned<2>(const CellList<2>&, const std::vector<Role>&,
                                const std::vector<std::uint32_t>&, std::vector<std::uint32_t>&,
                                std::vector<std::uint8_t>&);
template void fluidNearOwned<3>(const CellList<3>&, const std::vector<Role>&,
                                const std::vector<std::uint32_t>&, std::vector<std::uint32_t>&,
                                std::vector<std::uint8_t>&);

} // namespace sph
