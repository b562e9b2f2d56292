#pragma once
// Particle sets built in code for the probe tests: lattice blocks of one material.
#include "core/ParticleSet.hpp"
#include "io/Dictionary.hpp"
#include "kernels/Kernel.hpp"
#include "probes/Probe.hpp"
#include "support/TankCase.hpp"

#include <barrier>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace sph::test {

/// The particles of `p` at `items`, in that order.
template <int Dim>
ParticleSet<Dim> pick(const ParticleSet<Dim>& p, const std::vector<std::size_t>& items) {
  ParticleSet<Dim> out;
  out.materialNames = p.materialNames;
  out.resize(items.size());
  out.owned = items.size();
  for (std::size_t k = 0; k < items.size(); ++k) {
    const std::size_t i = items[k];
    out.position[k] = p.position[i];
    out.velocity[k] = p.velocity[i];
    out.mass[k] = p.mass[i];
    out.density[k] = p.density[i];
    out.pressure[k] = p.pressure[i];
    out.stress[k] = p.stress[i];
    out.plasticStrain[k] = p.plasticStrain[i];
    out.material[k] = p.material[i];
    out.role[k] = p.role[i];
    out.id[k] = p.id[i];
  }
  return out;
}

/// A case split into parts that stand for a parallel run's ranks, each run on its own thread
/// with a RunReduction over the parts (solver/RunFunction.hpp): part k holds the particles i of
/// `whole` with partOf[i] == k, in their order, and a gather gives part 0 the whole case's
/// particles in its selection, in the whole case's order (as parallel/FirstRankGather does),
/// and withNearby a part its own particles in the selection, then the other parts' within the
/// reach of their box, part by part (as parallel/NearbyExchange does).
/// run(k, particles, reduction) is called on every part at once.
template <int Dim>
void runInParts(const ParticleSet<Dim>& whole, const std::vector<int>& partOf, int parts,
                const std::function<void(int, const ParticleSet<Dim>&, RunReduction<Dim>&)>& run) {
  std::barrier sync(parts);
  std::vector<std::vector<std::size_t>> items(parts);
  for (std::size_t i = 0; i < whole.size(); ++i)
    items[partOf[i]].push_back(i);
  std::vector<std::vector<std::int64_t>> sums(parts);
  std::vector<std::vector<double>> maxima(parts);
  std::vector<std::vector<std::size_t>> selected(parts);
  const ParticleSelection<Dim>* selection = nullptr;
  ParticleSet<Dim> gathered, none;
  none.materialNames = whole.materialNames;
  std::vector<ParticleSet<Dim>> nearby(parts);
  std::vector<std::pair<Vec<Dim>, Vec<Dim>>> boxes(parts);

  struct Part final : RunReduction<Dim> {
    int me;
    const std::function<void()> wait;
    std::vector<std::vector<std::int64_t>>& sums;
    std::vector<std::vector<double>>& maxima;
    std::function<const ParticleSet<Dim>&(int, const ParticleSelection<Dim>&)> gatherFor;
    std::function<NearbyParticles<Dim>(int, const ParticleSelection<Dim>&, double)> nearbyFor;
    Part(int k, std::function<void()> w, std::vector<std::vector<std::int64_t>>& s,
         std::vector<std::vector<double>>& m,
         std::function<const ParticleSet<Dim>&(int, const ParticleSelection<Dim>&)> g,
         std::function<NearbyParticles<Dim>(int, const ParticleSelection<Dim>&, double)> n)
        : me(k), wait(std::move(w)), sums(s), maxima(m), gatherFor(std::move(g)),
          nearbyFor(std::move(n)) {}
    bool writes() const override { return me == 0; }
    void sum(std::vector<std::int64_t>& v) override {
      sums[me] = v;
      wait();
      for (std::size_t k = 0; k < v.size(); ++k) {
        v[k] = 0;
        for (const auto& s : sums)
          v[k] += s[k];
      }
      wait();
    }
    void largest(std::vector<double>& v) override {
      maxima[me] = v;
      wait();
      for (std::size_t k = 0; k < v.size(); ++k)
        for (const auto& m : maxima)
          v[k] = std::max(v[k], m[k]);
      wait();
    }
    const ParticleSet<Dim>& gather(const ParticleSet<Dim>&,
                                   const ParticleSelection<Dim>& s) override {
      return gatherFor(me, s);
    }
    NearbyParticles<Dim> withNearby(const ParticleSet<Dim>&, const ParticleSelection<Dim>& s,
                                    double reach) override {
      return nearbyFor(me, s, reach);
    }
  };
  const auto wait = [&] { sync.arrive_and_wait(); };
  const auto gatherFor = [&](int me, const ParticleSelection<Dim>& s) -> const ParticleSet<Dim>& {
    if (me == 0) selection = &s;
    wait();
    selected[me].clear();
    for (const std::size_t i : items[me])
      if (selection->contains(whole.position[i], whole.material[i])) selected[me].push_back(i);
    wait();
    if (me == 0) {
      std::vector<std::size_t> all;
      for (const auto& part : selected)
        all.insert(all.end(), part.begin(), part.end());
      std::sort(all.begin(), all.end());
      gathered = pick(whole, all);
    }
    wait();
    return me == 0 ? gathered : none;
  };
  const auto nearbyFor = [&](int me, const ParticleSelection<Dim>& s,
                             double reach) -> NearbyParticles<Dim> {
    std::vector<std::size_t> mine;
    Vec<Dim> lo = Vec<Dim>::Constant(1e300), hi = -lo;
    for (const std::size_t i : items[me])
      if (s.contains(whole.position[i], whole.material[i])) {
        mine.push_back(i);
        lo = lo.cwiseMin(whole.position[i]);
        hi = hi.cwiseMax(whole.position[i]);
      }
    boxes[me] = {lo, hi};
    wait();
    std::vector<std::size_t> near = mine;
    for (int k = 0; k < parts; ++k)
      if (k != me)
        for (const std::size_t i : items[k]) {
          const Vec<Dim>& x = whole.position[i];
          if (s.contains(x, whole.material[i]) &&
              (x.array() >= boxes[me].first.array() - reach).all() &&
              (x.array() <= boxes[me].second.array() + reach).all())
            near.push_back(i);
        }
    nearby[me] = pick(whole, near);
    wait();
    return {nearby[me], mine.size()};
  };
  std::vector<std::thread> threads;
  for (int k = 0; k < parts; ++k)
    threads.emplace_back([&, k] {
      const ParticleSet<Dim> mine = pick(whole, items[k]);
      Part reduction(k, wait, sums, maxima, gatherFor, nearbyFor);
      run(k, mine, reduction);
    });
  for (std::thread& t : threads)
    t.join();
}

/// Adds an nx x ny (x nz) block of particles with spacing dp, particle centres at
/// corner + (i + 1/2) dp a + (j + 1/2) dp b (+ (k + 1/2) dp c); V = dp^Dim exactly.
template <int Dim>
void addBlock(ParticleSet<Dim>& p, std::uint16_t material, Role role, const Vec<Dim>& corner,
              const Vec<Dim>& a, const Vec<Dim>& b, int na, int nb, double dp, double rho,
              int nc = 1) {
  for (int k = 0; k < (Dim == 3 ? nc : 1); ++k)
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < na; ++i) {
        Vec<Dim> x = corner + (i + 0.5) * dp * a + (j + 0.5) * dp * b;
        if constexpr (Dim == 3) {
          const Vec<3> c = a.cross(b).normalized();
          x += (k + 0.5) * dp * c;
        }
        const std::size_t n = p.size();
        p.resize(n + 1);
        p.position[n] = x;
        p.material[n] = material;
        p.role[n] = role;
        p.density[n] = rho;
        p.mass[n] = rho * std::pow(dp, Dim);
        p.id[n] = n;
      }
  p.owned = p.size();
}

template <int Dim>
RunView<Dim> viewOf(const ParticleSet<Dim>& p, double dp, double time = 0, double hFactor = 1.2,
                    KernelType k = KernelType::CubicSpline) {
  return RunView<Dim>{p, time, 0, hFactor * dp, static_cast<int>(k), dp};
}

inline ProbeContext contextIn(const std::filesystem::path& root, double startTime = 0,
                              const std::string& source = "sphProbe") {
  ProbeContext c;
  c.caseRoot = root;
  c.startTime = startTime;
  c.source = source;
  return c;
}

} // namespace sph::test
