#pragma once
// Adaptive time step, with the force and viscous limits of Morris, Fox & Zhu (1997), J. Comput.
// Phys. 136 (share/docs/sphSolve.md, system/controlDict):
//   dt = min( CFL h / max_i(c_i + |v_i|),  0.25 sqrt(h / max_i |a_i|),  0.125 h^2 / nu,
//             0.5 / max_i lambda_i )
// with lambda_i the drag rate of porous soil (the drag's inverse time scale: explicit
// integration of dv/dt = -lambda v is stable below 2 / lambda).
// clamped to maxDeltaT, reporting which criterion limited it. The solver then shortens the
// step that lands on a write time or endTime (StepChoice::landing), which is not a criterion.
#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

enum class StepLimit { CFL, Force, Viscous, Drag, MaxDeltaT };

inline const char* stepLimitName(StepLimit s) {
  switch (s) {
  case StepLimit::CFL:
    return "CFL";
  case StepLimit::Force:
    return "force";
  case StepLimit::Viscous:
    return "viscous";
  case StepLimit::Drag:
    return "drag";
  case StepLimit::MaxDeltaT:
    return "maxDeltaT";
  }
  return "?";
}

struct StepChoice {
  double dt;            // the step taken
  StepLimit limit;      // the criterion that limits the allowed step
  double allowed = 0;   // the step the criteria allow: dt is shorter on the way to a write
  bool landing = false; // the step ends exactly on the next write time or endTime
  int soilSubSteps = 1;  // the soil's steps within it (time/SoilSubCycling.hpp)
};

inline StepChoice chooseTimeStep(double h, double CFL, double maxSignal, double maxAccel,
                                 double maxNu, double maxDeltaT, double maxDragRate = 0.0) {
  StepChoice c{maxDeltaT, StepLimit::MaxDeltaT, maxDeltaT};
  const auto consider = [&](double dt, StepLimit why) {
    if (dt < c.dt) {
      c.dt = c.allowed = dt;
      c.limit = why;
    }
  };
  if (maxSignal > 0) consider(CFL * h / maxSignal, StepLimit::CFL);
  if (maxAccel > 0) consider(0.25 * std::sqrt(h / maxAccel), StepLimit::Force);
  if (maxNu > 0) consider(0.125 * h * h / maxNu, StepLimit::Viscous);
  if (maxDragRate > 0) consider(0.5 / maxDragRate, StepLimit::Drag);
  return c;
}

} // namespace sph
