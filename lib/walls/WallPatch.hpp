#pragma once
// A named group of wall particles with its boundary condition (share/docs/sphSolve.md,
// constant/wallPatches). sphGenerate writes constant/wallPatches and names each wall particle's
// material "wall:<patch>".
#include "walls/PrescribedMotion.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

enum class Slip { FreeSlip, NoSlip };

template <int Dim>
struct WallPatch {
  std::string name;
  Slip slip = Slip::FreeSlip;
  double frictionAngle = 0.0; // Coulomb bed friction for soil, degrees
  std::optional<PrescribedMotion<Dim>> motion;

  static constexpr const char* materialPrefix = "wall:";

  /// tan(delta) of the Coulomb bed friction for soil (walls/BedFrictionCoulomb.hpp); 0: none.
  double frictionTan() const { return std::tan(frictionAngle * std::numbers::pi / 180.0); }

  /// Reads one patch of constant/wallPatches: slip, frictionAngle, motion { }.
  static WallPatch fromDictionary(const std::string& name, const Dictionary& dict,
                                  const std::filesystem::path& caseRoot);
};

} // namespace sph
