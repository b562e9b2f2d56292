#pragma once
// The soil constitutive models a material may name by its `type` (constant/materials), and
// what the rest of the code asks of one. A model is a struct beside its own .cpp with
//   type                       its `type` keyword; fromDictionary(dict) reads it
//   rho                        bulk density, kg/m^3 (masses, volumes, the time step)
//   soundSpeed()               the wave speed of its stiffness, m/s (time step, viscosity)
//   restK0()                   sigma_h / sigma_v at rest (the geostatic initial stress)
//   alpha, beta                artificial viscosity (Monaghan 1992)
//   artificialStressEpsilon, artificialStressN  (Gray, Monaghan & Swift 2001)
//   densityMin, densityMax     the packing range, relative to rho
//   SRF                        the strength reduction factor (eq. 14; sphSafetyFactor sets it)
//   describe(os)               its constants for the run log
//   coefficients()             its stress update with the constants evaluated once:
//                              integrate(sigma, strainRate, spin, dt, plasticStrain)
// Adding a model: its files, an include and its entry in SoilModel below.
#include "core/Types.hpp"
#include "materials/DruckerPragerBui2008.hpp"
#include "materials/Spin.hpp"

#include <concepts>
#include <iosfwd>
#include <utility>
#include <variant>

namespace sph {

using SoilModel = std::variant<DruckerPragerBui2008>;

class Dictionary;

template <class M>
concept SoilConstitutiveModel = requires(const M& m, const Dictionary& dict, std::ostream& os,
                                         SymTensor& sigma, const SymTensor& strainRate,
                                         const Spin& spin, double dt, double& plasticStrain) {
  { M::type } -> std::convertible_to<const char*>;
  { M::fromDictionary(dict) } -> std::same_as<M>;
  { m.rho } -> std::convertible_to<double>;
  { m.soundSpeed() } -> std::convertible_to<double>;
  { m.restK0() } -> std::convertible_to<double>;
  { m.alpha } -> std::convertible_to<double>;
  { m.beta } -> std::convertible_to<double>;
  { m.artificialStressEpsilon } -> std::convertible_to<double>;
  { m.artificialStressN } -> std::convertible_to<double>;
  { m.densityMin } -> std::convertible_to<double>;
  { m.densityMax } -> std::convertible_to<double>;
  { m.SRF } -> std::convertible_to<double>;
  m.describe(os);
  m.coefficients().integrate(sigma, strainRate, spin, dt, plasticStrain);
};

namespace detail {
template <class>
struct SoilCoefficientsOf;
template <class... M>
struct SoilCoefficientsOf<std::variant<M...>> {
  static_assert((SoilConstitutiveModel<M> && ...));
  using type = std::variant<decltype(std::declval<const M&>().coefficients())...>;
};
} // namespace detail

/// The run's form of each model: its coefficients(), one alternative a model.
using SoilCoefficients = detail::SoilCoefficientsOf<SoilModel>::type;

/// A soil particle's stress update over dt by its model (Drucker-Prager: eq. 9, Jaumann rate,
/// then the return to the yield surface); adds the plastic strain increment to plasticStrain.
/// One dispatch a particle, none a pair: a test of the index per model before the last, which
/// is taken without one (std::visit's table of calls would keep the integrator's loops from
/// inlining their per-particle update, water's included).
template <std::size_t I = 0>
inline void integrateStress(const SoilCoefficients& model, SymTensor& sigma,
                            const SymTensor& strainRate, const Spin& spin, double dt,
                            double& plasticStrain) {
  if constexpr (I + 1 < std::variant_size_v<SoilCoefficients>)
    if (model.index() != I)
      return integrateStress<I + 1>(model, sigma, strainRate, spin, dt, plasticStrain);
  std::get_if<I>(&model)->integrate(sigma, strainRate, spin, dt, plasticStrain);
}

/// integrateStress() of N soil particles of one model at once: its coefficients'
/// integrateTogether where it has one (the Drucker-Prager update overlaps the points' chains of
/// square roots and divisions, materials/DruckerPragerBui2008.hpp), else one after the other.
template <int N, std::size_t I = 0>
inline void integrateStressTogether(const SoilCoefficients& model, const StressPoint (&points)[N],
                                    double dt) {
  if constexpr (I + 1 < std::variant_size_v<SoilCoefficients>)
    if (model.index() != I) return integrateStressTogether<N, I + 1>(model, points, dt);
  const auto& k = *std::get_if<I>(&model);
  if constexpr (requires { k.template integrateTogether<N>(points, dt); }) {
    k.template integrateTogether<N>(points, dt);
  } else {
    for (const StressPoint& q : points)
      k.integrate(*q.sigma, *q.strainRate, *q.spin, dt, *q.plasticStrain);
  }
}

} // namespace sph
