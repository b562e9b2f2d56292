// The members of RateEvaluation<Dim>. They inline every physics pass for both kernels, the
// heaviest compile of the build: RateEvaluation2D.cpp and RateEvaluation3D.cpp instantiate
// one dimension each, so that the two compile side by side.
#include "solver/RateEvaluation.hpp"

#include "physics/PorousFlowBuiNguyen2017.hpp"
#include "physics/SoilMomentumBui2008.hpp"
#include "physics/ViscousDampingSoil.hpp"
#include "physics/WaterContinuityMomentum.hpp"
#include "walls/WallAdami2012.hpp"

namespace sph {

template <int Dim>
RateEvaluation<Dim>::RateEvaluation(const CaseSetup<Dim>& setup, double toolDamping, std::size_t n)
    : setup_(setup), toolDamping_(toolDamping) {
  wallViscousVelocity_.assign(n, VecD::Zero());
  bedNormal_.assign(setup.hasSoil && setup.bedFriction ? n : 0, VecD::Zero());
  if (setup.hasSoil) artificialStress_.resize(n);
}

template <int Dim>
RateStats RateEvaluation<Dim>::operator()(double t, ParticleSet<Dim>& p, const CellList<Dim>& cells,
                                          const std::vector<VecD>& wallAccel,
                                          IntegratorState<Dim>& s, PhaseTimes& times) {
  const CaseSetup<Dim>& c = setup_;
  const PhaseTable& phases = c.phases;
  RateStats stats;
  withKernel<Dim>(c.control.kernel, c.h, [&](const auto& kernel) {
    {
      ScopedPhaseTimer timer(times.walls);
      if (c.porous) {
        countPorousSoil<Dim>(p, phases, porousSoilBefore_);
        porosityOfPores<Dim>(kernel, cells, p, phases, c.leastPorosity, porousSoilBefore_,
                             s.porosity);
      }
      wallAdami2012<Dim>(kernel, cells, p, phases, wallAccel, c.g, wallViscousVelocity_, bedNormal_,
                         s.porosity);
    }
    ScopedPhaseTimer timer(times.rates);
    if (c.soilAndWater) waterAtSoil<Dim>(kernel, cells, p, phases, c.g, s.waterAtSoil);
    RateInputs<Dim> in{&p,
                       &cells,
                       &phases,
                       &wallViscousVelocity_,
                       &bedNormal_,
                       c.soilAndWater ? &s.waterAtSoil : nullptr,
                       c.g,
                       c.h,
                       c.control.CFL,
                       c.porous ? &s.porosity : nullptr};
    stats = waterContinuityMomentum<Dim>(kernel, in, pairFactors_, s.accel, s.densityRate);
    if (!c.hasSoil) return 0;
    artificialStressGray2001<Dim>(p, phases, artificialStress_);
    stats.merge(soilMomentumBui2008<Dim>(
        kernel, in, pairFactors_, artificialStress_, c.dp,
        SoilRateOutputs<Dim>{&s.accel, &s.densityRate, &s.strainRate, &s.spin}));
    if (c.porous)
      stats.merge(porousFlowBuiNguyen2017<Dim>(kernel, cells, p, phases, s.porosity, c.g, s.accel));
    const double damping = toolDamping_ > 0.0               ? toolDamping_
                           : t < c.control.soilDampingUntil ? c.control.soilDamping
                                                            : 0.0;
    viscousDampingSoil<Dim>(p, damping, s.accel);
    return 0;
  });
  return stats;
}

} // namespace sph
