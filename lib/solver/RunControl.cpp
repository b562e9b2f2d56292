#include "solver/RunControl.hpp"

#include "io/Dictionary.hpp"

namespace sph {

RunControl RunControl::kernelFromDictionary(const Dictionary& d) {
  RunControl rc;
  if (d.found("dimension")) {
    rc.dimension = d.get<int>("dimension");
    if (rc.dimension != 2 && rc.dimension != 3) d.error("dimension", "must be 2 or 3");
  }
  rc.kernel = kernelFromName(d.getChoice("kernel", kernelNames(), "cubicSpline"));
  rc.hFactor = d.getPositive("hFactor", rc.hFactor);
  if (d.found("dp")) rc.dp = d.getPositive("dp");
  return rc;
}

RunControl RunControl::fromDictionary(const Dictionary& d) {
  RunControl rc = kernelFromDictionary(d);
  rc.startFrom = d.getChoice("startFrom", {"startTime", "latestTime"}, rc.startFrom);
  rc.startTime = d.get<double>("startTime", rc.startTime);
  rc.endTime = d.get<double>("endTime");
  rc.writeInterval = d.getPositive("writeInterval");
  if (rc.endTime <= rc.startTime) d.error("endTime", "must be later than startTime");
  rc.integrator = d.getChoice("integrator", {"symplectic", "leapfrog"}, "symplectic") == "leapfrog"
                      ? IntegratorType::Leapfrog
                      : IntegratorType::Symplectic;
  rc.CFL = d.getPositive("CFL", rc.CFL);
  if (rc.CFL > 1.0) d.error("CFL", "must not exceed 1 (0.2 is the usual choice)");
  rc.soilSubCycling = d.get<bool>("soilSubCycling", rc.soilSubCycling);
  if (rc.soilSubCycling && rc.integrator != IntegratorType::Leapfrog)
    d.error("soilSubCycling", "sub-cycles the leapfrog's step: it needs integrator leapfrog");
  rc.maxDeltaT = d.getPositive("maxDeltaT", rc.maxDeltaT);
  rc.minDeltaT = d.getPositive("minDeltaT", rc.minDeltaT);
  rc.logInterval = d.getPositive("logInterval", rc.logInterval);
  if (const Dictionary* dom = d.findSubDict("domain")) {
    rc.domainMin = dom->get<std::vector<double>>("min");
    rc.domainMax = dom->get<std::vector<double>>("max");
    if (rc.domainMin->size() != rc.domainMax->size() || rc.domainMin->size() < 2 ||
        rc.domainMin->size() > 3)
      dom->error("max", "min and max must be vectors of the same dimension (2 or 3)");
    for (std::size_t k = 0; k < rc.domainMin->size(); ++k)
      if ((*rc.domainMax)[k] <= (*rc.domainMin)[k]) dom->error("max", "max must exceed min");
  }
  if (const Dictionary* damp = d.findSubDict("soilDamping")) {
    rc.soilDamping = damp->getPositive("coefficient");
    rc.soilDampingUntil = damp->get<double>("until");
    if (rc.soilDampingUntil <= rc.startTime)
      damp->error("until", "must be later than startTime (the damping would never act)");
  } else if (d.found("soilDamping")) {
    d.error("soilDamping", "expected a sub-dictionary { coefficient C; until T; }");
  }
  d.allowKeys({"functions", "FoamFile"});
  return rc;
}

} // namespace sph
