#include "materials/Water.hpp"

#include "io/Dictionary.hpp"

#include <ostream>

namespace sph {

Water Water::fromDictionary(const Dictionary& d) {
  Water w;
  const double rho0 = d.getPositive("rho0", 1000.0);
  const double c0 = d.getPositive("c0");
  w.eos = TaitEOS(rho0, c0, d.getPositive("gamma", 7.0));
  if (const Dictionary* v = d.findSubDict("viscosity")) {
    w.alpha = v->get<double>("alpha", w.alpha);
    w.beta = v->get<double>("beta", w.beta);
    w.nu = v->get<double>("nu", w.nu);
    if (w.alpha < 0 || w.beta < 0 || w.nu < 0)
      v->error("alpha", "viscosity coefficients must not be negative");
  }
  if (const Dictionary* dd = d.findSubDict("densityDiffusion")) {
    w.delta = dd->get<double>("delta", w.delta);
    if (w.delta < 0) dd->error("delta", "must not be negative");
  }
  return w;
}

void Water::describe(std::ostream& os) const {
  os << "water, rho0 " << eos.rho0() << ", c0 " << eos.c0() << ", gamma " << eos.gamma()
     << ", alpha " << alpha << ", beta " << beta << ", nu " << nu << ", delta " << delta << "\n";
}

} // namespace sph
