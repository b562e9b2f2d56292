#include "io/SubdomainMerge.hpp"

#include "core/AppendParticles.hpp"
#include "core/Error.hpp"
#include "neighbours/Reorder.hpp"

#include <algorithm>
#include <numeric>
#include <string>

namespace sph {

namespace fs = std::filesystem;

template <int Dim>
MergedParticles<Dim> mergeSubdomains(const std::vector<fs::path>& files) {
  if (files.empty()) throw InputError("no processor file to merge");
  MergedParticles<Dim> merged;
  std::vector<std::size_t> fileOf; // per merged particle, for the message on a repeated id
  ParticleFileInfo first;
  for (std::size_t k = 0; k < files.size(); ++k) {
    ParticleFileInfo info = readParticleHeader(files[k]);
    if (info.dimension != Dim)
      throw InputError(files[k].string() + ": " + std::to_string(info.dimension) + "D, but " +
                       files[0].string() + " is " + std::to_string(Dim) + "D");
    const ParticleSet<Dim> part = readParticles<Dim>(files[k], &info);
    if (k == 0) {
      first = info;
      merged.time = info.time;
      merged.step = info.step;
      merged.particles.materialNames = part.materialNames;
    } else {
      const auto disagree = [&](const std::string& what) {
        return InputError(files[k].string() + ": its " + what + " differs from " +
                          files[0].string() + "'s");
      };
      if (info.time != first.time) throw disagree("time");
      if (info.step != first.step) throw disagree("step");
      if (part.materialNames != merged.particles.materialNames) throw disagree("material list");
    }
    std::vector<std::size_t> all(part.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    appendParticles(merged.particles, part, all);
    fileOf.resize(merged.particles.size(), k);
  }

  ParticleSet<Dim>& p = merged.particles;
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (p.id[order[k]] == p.id[order[k - 1]])
      throw InputError("particle id " + std::to_string(p.id[order[k]]) + " is in both " +
                       files[fileOf[order[k - 1]]].string() + " and " +
                       files[fileOf[order[k]]].string());
  Reorder<Dim>().apply(p, order);
  return merged;
}

template MergedParticles<2> mergeSubdomains<2>(const std::vector<fs::path>&);
template MergedParticles<3> mergeSubdomains<3>(const std::vector<fs::path>&);

} // namespace sph
