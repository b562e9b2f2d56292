#pragma once
// A soil-water pair of constant/materials `interactions`: the coupling model and its
// constants.
//   virtualProperties (default, the reference paper's section 2.3): the soil is impermeable;
//     each phase sees the other through interpolated properties (physics/SoilWaterInterface.hpp)
//     and the soil carries the water's pressure p~ interpolated at its particles:
//     stress effective (default): p~ is the pore pressure, recomputed every step; yield, the
//       return mapping and bed friction act on Terzaghi's effective stress sigma' = sigma + p~ I,
//       while the momentum takes the total stress sigma (so the pore pressure's gradient);
//     stress total: the paper read literally, yield on the total stress, and the soil's
//       isotropic stress kept at least as compressive as p~ (carryWaterPressure).
//   porous: water enters and crosses the soil's pores (porosity n, grain diameter d), with
//     Ergun's drag on the relative velocity (DragErgun1952.hpp); the soil's stress is
//     effective stress, the water's pressure acts on the grains by buoyancy
//     (physics/PorousFlowBuiNguyen2017.hpp).
#include "materials/DragErgun1952.hpp"

#include <cstdint>

namespace sph {

enum class PoreStress { Effective, Total };
enum class Coupling { VirtualProperties, Porous };

struct SoilWaterInteraction {
  std::uint16_t water = 0, soil = 0; // material ids
  Coupling coupling = Coupling::VirtualProperties;
  PoreStress stress = PoreStress::Effective; // virtualProperties
  DragErgun1952 drag;                        // porous
};

} // namespace sph
