#include "probes/Interpenetration.hpp"

#include "io/Dictionary.hpp"

namespace sph {

template <int Dim>
Interpenetration<Dim>::Interpenetration(const std::string& name, const Dictionary& dict,
                                        const ProbeContext& context)
    : Probe<Dim>(name, dict, context) {
  const auto phases = dict.get<std::vector<std::string>>("phases");
  if (phases.size() != 2 || phases[0] == phases[1])
    dict.error("phases", "expected two different phases, e.g. (water soil)");
  a_ = PhaseSelector(phases[0], this->where(dict, "phases"));
  b_ = PhaseSelector(phases[1], this->where(dict, "phases"));
}

template <int Dim>
ParticleSelection<Dim> Interpenetration<Dim>::selection(const RunMaterials& materials,
                                                        double /*h*/) const {
  std::vector<char> take = a_.materials(materials);
  const std::vector<char> inB = b_.materials(materials);
  for (std::size_t m = 0; m < take.size(); ++m)
    take[m] = take[m] || inB[m];
  return ParticleSelection<Dim>::ofMaterials(std::move(take));
}

template <int Dim>
void Interpenetration<Dim>::sample(const RunView<Dim>& view) {
  std::vector<char> inA = a_.materials(view), inB = b_.materials(view), inEither = inA;
  for (std::size_t m = 0; m < inEither.size(); ++m)
    inEither[m] = inEither[m] || inB[m];
  RunReduction<Dim>& reduction = view.reduction();
  const NearbyParticles<Dim> near =
      reduction.withNearby(view.particles, ParticleSelection<Dim>::ofMaterials(inEither),
                           KernelInterpolator<Dim>::reach(view.h));
  const ParticleSet<Dim>& p = near.particles;
  const auto phaseOf = [&](const std::vector<char>& in) {
    return KernelInterpolator<Dim>(
        p,
        [&](std::size_t i) {
          return p.role[i] != Role::Wall && p.material[i] < in.size() && in[p.material[i]];
        },
        view.h, static_cast<KernelType>(view.kernel));
  };
  const KernelInterpolator<Dim> cA = phaseOf(inA), cB = phaseOf(inB);
  std::vector<std::int64_t> counts(4, 0); // nA, nB, A in B, B in A
  for (std::size_t i = 0; i < near.own; ++i) {
    if (p.role[i] == Role::Wall) continue;
    const std::uint16_t m = p.material[i];
    if (m < inA.size() && inA[m]) {
      ++counts[0];
      counts[2] += cB.kernelSumExceeds(p.position[i], surfaceFraction);
    } else if (m < inB.size() && inB[m]) {
      ++counts[1];
      counts[3] += cA.kernelSumExceeds(p.position[i], surfaceFraction);
    }
  }
  reduction.sum(counts);
  if (!reduction.writes()) return;
  const std::string a = a_.phase(), b = b_.phase();
  const auto share = [](std::int64_t k, std::int64_t n) {
    return n > 0 ? static_cast<double>(k) / static_cast<double>(n) : 0.0;
  };
  this->output(
          "fraction",
          "interpenetration " + this->name_ + ": the share of " + a +
              " particles where the phase fraction of " + b + " exceeds 1/2, and of " + b + " in " +
              a + "; then the counts",
          {a + "-" + b},
          {a + "_in_" + b, b + "_in_" + a, "count_" + a + "_in_" + b, "count_" + b + "_in_" + a})
      .write(view.time, {share(counts[2], counts[0]), share(counts[3], counts[1]),
                         static_cast<double>(counts[2]), static_cast<double>(counts[3])});
}

template <int Dim>
void Interpenetration<Dim>::plot() {
  const std::string a = a_.phase(), b = b_.phase();
  this->plotField("fraction", "fraction", "Interpenetration of " + a + " and " + b, "time t (s)",
                  "share of the phase's particles", {{2, a + " in " + b}, {3, b + " in " + a}}, "1",
                  this->reference_);
}

template class Interpenetration<2>;
template class Interpenetration<3>;

} // namespace sph
