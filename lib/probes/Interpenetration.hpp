#pragma once
// interpenetration: how many particles of each of two phases sit inside the other (soil and
// water meeting at a dynamic interface, cases/backToBack2D and cases/submergedSoil2D).
//
//   mixing { type interpenetration; phases (water soil); interval 0.01; }
//
// A particle of A is inside B where the phase fraction of B at it (PhaseFraction.hpp) exceeds
// 1/2: more than half its kernel support is filled with B. A particle on its own side of a
// sharp flat interface, dp/2 from it, sees well under 1/2 of the other phase. The phase
// fraction is summed exactly and rounded once before it is compared (KernelInterpolator::
// kernelSumExceeds), so that a count is the same on any number of ranks. Writes fraction.dat:
// the share of A's particles inside B, of B's inside A, and the two counts.
#include "probes/PhaseFraction.hpp"
#include "probes/Probe.hpp"

namespace sph {

template <int Dim>
class Interpenetration : public Probe<Dim> {
public:
  Interpenetration(const std::string& name, const Dictionary& dict, const ProbeContext& context);
  void sample(const RunView<Dim>& view) override;
  void plot() override;
  /// The particles of both phases, wherever they are.
  ParticleSelection<Dim> selection(const RunMaterials& materials, double h) const override;
  /// Each rank counts its own particles over them and the other ranks' within a support
  /// (RunReduction::withNearby); the counts add over the ranks.
  bool distributed() const override { return true; }

private:
  PhaseSelector a_, b_;
};

} // namespace sph
