#include "parallel/DecomposeSettings.hpp"

#include "io/Dictionary.hpp"

#include <algorithm>

namespace sph {

std::string methodName(PartitionMethod method) {
  return method == PartitionMethod::RecursiveCoordinateBisection ? "rcb" : "hsfc";
}

DecomposeSettings DecomposeSettings::fromDictionary(const Dictionary& d) {
  DecomposeSettings s;
  s.numberOfSubdomains = d.get<int>("numberOfSubdomains");
  if (s.numberOfSubdomains < 1) d.error("numberOfSubdomains", "must be at least 1");
  s.method = d.getChoice("method", {"rcb", "hsfc"}, "rcb") == "rcb"
                 ? PartitionMethod::RecursiveCoordinateBisection
                 : PartitionMethod::HilbertSpaceFillingCurve;
  if (const Dictionary* w = d.findSubDict("weights")) {
    for (Role r : {Role::Water, Role::Soil, Role::Wall}) {
      const std::string kind = roleName(r);
      s.weights.byRole[static_cast<std::size_t>(r)] = w->getPositive(kind, s.weights[r]);
    }
    // A far wall does part of a wall's work beside the fluid (the skip), never more.
    const double wall = s.weights[Role::Wall];
    s.weights.wallFar = w->getPositive("wallFar", std::min(KindWeights::kWallFar, wall));
    if (s.weights.wallFar > wall)
      w->error("wallFar", "must not exceed wall: a wall particle with no fluid near does "
                          "part of the work of one beside the fluid");
  }
  if (const Dictionary* b = d.findSubDict("balance")) {
    s.rebalance = true;
    s.balanceInterval = b->get<long>("interval", s.balanceInterval);
    if (s.balanceInterval < 1) b->error("interval", "must be at least 1 (steps)");
    s.balanceThreshold = b->get<double>("threshold", s.balanceThreshold);
    if (!(s.balanceThreshold >= 1.0))
      b->error("threshold", "must be at least 1 (the largest subdomain's weight over the mean)");
  }
  d.checkUnknownKeys();
  return s;
}

DecomposeSettings DecomposeSettings::fromFile(const std::filesystem::path& file) {
  return fromDictionary(Dictionary::fromFile(file));
}

} // namespace sph
