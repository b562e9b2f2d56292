#include "parallel/DecompositionSummary.hpp"

#include <algorithm>

namespace sph {

double imbalanceOf(double largest, double total, std::size_t parts) {
  if (parts == 0 || total <= 0.0) return 1.0;
  return largest / (total / static_cast<double>(parts));
}

double DecompositionSummary::totalWeight() const {
  double total = 0.0;
  for (const SubdomainLoad& s : subdomains)
    total += s.weight;
  return total;
}

double DecompositionSummary::share(std::size_t k) const {
  const double total = totalWeight();
  return total > 0.0 ? subdomains[k].weight / total : 0.0;
}

double DecompositionSummary::imbalance() const {
  double largest = 0.0;
  for (const SubdomainLoad& s : subdomains)
    largest = std::max(largest, s.weight);
  return imbalanceOf(largest, totalWeight(), subdomains.size());
}

std::size_t DecompositionSummary::emptySubdomains() const {
  return static_cast<std::size_t>(std::count_if(
      subdomains.begin(), subdomains.end(), [](const SubdomainLoad& s) { return s.cells == 0; }));
}

template <int Dim>
DecompositionSummary summarise(const ParticleSet<Dim>& p, const std::vector<int>& ownerOfParticle,
                               const OccupiedCells<Dim>& cells, const std::vector<int>& ownerOfCell,
                               int parts) {
  DecompositionSummary s;
  s.subdomains.resize(static_cast<std::size_t>(parts));
  for (std::size_t i = 0; i < ownerOfParticle.size(); ++i) {
    SubdomainLoad& load = s.subdomains[static_cast<std::size_t>(ownerOfParticle[i])];
    ++load.particlesByRole[static_cast<std::size_t>(p.role[i])];
    if (p.role[i] == Role::Wall && !cells.fluidNear[cells.slotOfParticle[i]]) ++load.farWalls;
  }
  for (std::size_t k = 0; k < ownerOfCell.size(); ++k) {
    SubdomainLoad& load = s.subdomains[static_cast<std::size_t>(ownerOfCell[k])];
    ++load.cells;
    load.weight += cells.weight[k];
  }
  return s;
}

template DecompositionSummary summarise<2>(const ParticleSet<2>&, const std::vector<int>&,
                                           const OccupiedCells<2>&, const std::vector<int>&, int);
template DecompositionSummary summarise<3>(const ParticleSet<3>&, const std::vector<int>&,
                                           const OccupiedCells<3>&, const std::vector<int>&, int);

} // namespace sph
