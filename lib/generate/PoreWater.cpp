#include "generate/PoreWater.hpp"

#include "neighbours/CellList.hpp"
#include "neighbours/Reorder.hpp"
#include "physics/PhaseConstants.hpp"
#include "physics/PorousFlowBuiNguyen2017.hpp"

#include <algorithm>

namespace sph {

template <int Dim>
void setSuperficialDensity(ParticleSet<Dim>& p, const MaterialTable& materials, KernelType kernel,
                           double h, double cellVolume) {
  if (p.size() == 0) return;
  PhaseTable phases;
  double leastPorosity = 1.0;
  for (std::uint16_t id = 0; id < materials.size(); ++id) {
    phases.push_back(phaseOfMaterial(materials, id));
    if (phases.back().porous) leastPorosity = std::min(leastPorosity, phases.back().porosity);
  }
  for (std::size_t k = materials.size(); k < p.materialNames.size(); ++k)
    phases.push_back(wallPhase(materials, static_cast<int>(k - materials.size())));

  // The porosity pass needs the particles sorted by cell: a sorted copy, read back in order.
  ParticleSet<Dim> sorted = p;
  Vec<Dim> lo = p.position[0], hi = p.position[0];
  for (const Vec<Dim>& x : p.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  std::vector<double> eps(p.size(), 1.0);
  withKernel<Dim>(kernel, h, [&](const auto& W) {
    CellList<Dim> cells;
    cells.setup(lo, hi, W.support());
    std::vector<std::uint32_t> order;
    cells.build(sorted.position, sorted.size(), order);
    Reorder<Dim>().apply(sorted, order);
    std::vector<std::uint32_t> before;
    std::vector<double> sortedEps(p.size(), 1.0);
    countPorousSoil<Dim>(sorted, phases, before);
    porosityOfPores<Dim>(W, cells, sorted, phases, leastPorosity, before, sortedEps);
    for (std::size_t k = 0; k < order.size(); ++k)
      eps[order[k]] = sortedEps[k];
  });
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.role[i] != Role::Water) continue;
    p.density[i] = eps[i] * materials[p.material[i]].water().eos.density(p.pressure[i]);
    p.mass[i] = p.density[i] * cellVolume;
  }
}

template void setSuperficialDensity<2>(ParticleSet<2>&, const MaterialTable&, KernelType, double,
                                       double);
template void setSuperficialDensity<3>(ParticleSet<3>&, const MaterialTable&, KernelType, double,
                                       double);

} // namespace sph
