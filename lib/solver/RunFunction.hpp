#pragma once
// An in-run function of controlDict's `functions { NAME { type TYPE; interval DT; ... } }`,
// sampled by sphSolve every `interval` of simulated time (the probes). One virtual call
// per sample, never per particle.
#include "core/ParticleSet.hpp"
#include "solver/ParticleSelection.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sph {

class Dictionary;
class CaseDirectory;

/// The run's materials by material id: the particle file's names and each one's role.
struct RunMaterials {
  std::vector<std::string> names;
  std::vector<Role> roles;
};

/// What a kernel sum at this rank's particles reads (RunReduction::withNearby): in
/// [0, own) this rank's owned particles, those of the selection at least (the serial run's:
/// every one), in [own, particles.owned) other ranks' particles of the selection near them.
template <int Dim>
struct NearbyParticles {
  const ParticleSet<Dim>& particles;
  std::size_t own;
};

/// How a distributed function's parts come together (share/docs/parallel.md, "In-run
/// functions"): each rank computes partial results over its owned particles and reduces them
/// through this, lib/parallel's over MPI (parallel/FunctionReduction.hpp), the serial run's
/// with one part (SerialReduction). Every call is collective: every rank makes the same calls
/// with vectors of the same sizes, and gets the same results.
template <int Dim>
class RunReduction {
public:
  virtual ~RunReduction() = default;
  /// Whether this rank writes the functions' files (rank 0; the serial run).
  virtual bool writes() const = 0;
  /// Element by element over the ranks (integers: exact in any order, as ExactSum's words).
  virtual void sum(std::vector<std::int64_t>& values) = 0;
  virtual void largest(std::vector<double>& values) = 0;
  /// Every rank's owned particles inside `selection` (the writing rank's), on the writing rank
  /// in the serial run's order (the serial array restricted to them); none on the others.
  virtual const ParticleSet<Dim>& gather(const ParticleSet<Dim>& owned,
                                         const ParticleSelection<Dim>& selection) = 0;

  /// This rank's owned particles inside `selection`, then every other rank's inside it within
  /// `reach` of their bounding box, so that a kernel sum at one of this rank's over the set
  /// given back has every term the serial run's has (in another order: the sums must be
  /// order-free, KernelInterpolator::kernelSumExceeds). The set holds the positions, masses,
  /// densities, materials, roles and ids; the others' copies come from their exchange at this
  /// call, so a sample reads the current state.
  virtual NearbyParticles<Dim> withNearby(const ParticleSet<Dim>& owned,
                                          const ParticleSelection<Dim>& selection,
                                          double reach) = 0;

  /// The particles gathered by this sample's gathers, and the case's (collective: the sum of
  /// `owned` over the ranks); the count starts again.
  virtual std::pair<std::size_t, std::size_t> takeGathered(std::size_t owned) { return {0, owned}; }
  /// The copies that this sample's withNearby calls brought to the ranks, summed over them
  /// (collective); the count starts again.
  virtual std::size_t takeNearby() { return 0; }

  void least(std::vector<double>& values) {
    for (double& v : values)
      v = -v;
    largest(values);
    for (double& v : values)
      v = -v;
  }
};

/// The serial run's reduction: one part, so each reduction returns its input and a gather the
/// particles themselves (a function reads only those of its selection among them).
template <int Dim>
class SerialReduction final : public RunReduction<Dim> {
public:
  bool writes() const override { return true; }
  void sum(std::vector<std::int64_t>&) override {}
  void largest(std::vector<double>&) override {}
  const ParticleSet<Dim>& gather(const ParticleSet<Dim>& owned,
                                 const ParticleSelection<Dim>&) override {
    return owned;
  }
  /// Every particle is this part's own: a function reads those of its selection among them.
  NearbyParticles<Dim> withNearby(const ParticleSet<Dim>& owned, const ParticleSelection<Dim>&,
                                  double) override {
    return {owned, owned.owned};
  }
};

/// What a function sees of the run at a sample: the particles (sorted by cell) and the
/// kernel settings, so that it can interpolate. In a parallel run the particles are those
/// that the due functions select (RunFunction::selection), in the serial run's order; for a
/// distributed function (RunFunction::distributed) this rank's owned particles.
template <int Dim>
struct RunView {
  const ParticleSet<Dim>& particles;
  double time;
  long step;
  double h;
  int kernel;    // KernelType
  double dp = 0; // particle spacing, m: probes scan surfaces in steps of dp/4
  // The run's materials; null: a material's role is its first particle's (sphProbe, which
  // reads every particle).
  const RunMaterials* materials = nullptr;
  // How a distributed function's parts come together; null: the serial run's, one part.
  RunReduction<Dim>* reducer = nullptr;

  RunReduction<Dim>& reduction() const {
    static SerialReduction<Dim> serial; // stateless
    return reducer ? *reducer : serial;
  }
};

template <int Dim>
class RunFunction {
public:
  virtual ~RunFunction() = default;
  virtual const std::string& name() const = 0;
  /// Simulated time between samples; 0 samples every step.
  virtual double interval() const = 0;
  virtual void execute(const RunView<Dim>& view) = 0;
  /// True: execute runs on every rank over its owned particles and combines the ranks' parts
  /// through view.reduction(), writing where it writes(), so that no rank holds a whole phase;
  /// its output is the same bits on any number of ranks. False: it runs on rank 0 alone over
  /// the particles of selection() gathered there.
  virtual bool distributed() const { return false; }
  /// The particles the samples read (h: the run's smoothing length). execute's output must
  /// depend only on the view's particles inside it, in the view's order: a parallel run's view
  /// holds the due functions' selections, a subset of the serial run's array in its order.
  /// By default every particle.
  virtual ParticleSelection<Dim> selection(const RunMaterials& /*materials*/, double /*h*/) const {
    return ParticleSelection<Dim>::all();
  }
  /// Called once at the end of the run where the reduction writes (flush files, plots).
  virtual void end() {}
};

/// Makes the function `name` of controlDict's functions from its sub-dictionary `dict`;
/// `startTime` is the run's (the function's output folder).
template <int Dim>
using MakeRunFunction =
    std::function<std::unique_ptr<RunFunction<Dim>>(const std::string& name, const Dictionary& dict,
                                                    const CaseDirectory& caseDir,
                                                    double startTime)>;

/// Who makes the in-run functions, in 2D and in 3D. The solver knows no function type: the
/// caller gives it a factory (sphSolve the probes', probes/Probe.hpp probeFunctions()), so the
/// solver links without the probes (share/docs/library.md). A run given none makes no function,
/// and a case that asks for one is an InputError.
struct RunFunctionFactory {
  MakeRunFunction<2> make2D;
  MakeRunFunction<3> make3D;

  template <int Dim>
  const MakeRunFunction<Dim>& make() const {
    if constexpr (Dim == 2)
      return make2D;
    else
      return make3D;
  }
};

} // namespace sph
