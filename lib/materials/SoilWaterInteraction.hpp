#pragma once
// A soil-water pair of constant/materials `interactions` and how the soil carries the water's
// pressure p~ interpolated at its particles (physics/SoilWaterInterface.hpp):
//   effective (default): p~ is the pore pressure, recomputed every step; yield, the return
//     mapping and bed friction act on Terzaghi's effective stress sigma' = sigma + p~ I,
//     while the momentum takes the total stress sigma (so the pore pressure's gradient);
//   total: the reference paper read literally, yield on the total stress, and the soil's
//     isotropic stress kept at least as compressive as p~ (carryWaterPressure).
#include <cstdint>

namespace sph {

enum class PoreStress { Effective, Total };

struct SoilWaterInteraction {
  std::uint16_t water = 0, soil = 0; // material ids
  PoreStress stress = PoreStress::Effective;
};

} // namespace sph
