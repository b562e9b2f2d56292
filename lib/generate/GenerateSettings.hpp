#pragma once
// system/generateDict, read and checked (every key: share/docs/sphGenerate.md).
//
//   geometry  "geometry/tank.geo";   dp 0.01;   dimension 2;   lattice square;
//   regions
//   {
//     water { material water; velocity (0 0); }
//     bed   { material gravel; saturated yes; }   // pore water below waterLevel
//     tank  { wall tank; layers 3; slip noSlip; frictionAngle 0; }
//     air   ignore;
//   }
#include "core/Types.hpp"
#include "generate/Lattice.hpp"
#include "solver/RunControl.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

/// A wall patch of constant/wallPatches: what the solver needs to treat its particles.
struct WallPatch {
  std::string name;
  std::string slip = "noSlip"; // freeSlip | noSlip
  double frictionAngle = 0;    // degrees, soil's Coulomb bed friction (BedFrictionCoulomb)
  std::string motion;          // the motion sub-dictionary as text; empty = fixed
  std::string firstGroup;      // the group that defined it, for messages
};

enum class RegionUse { Material, Wall, Ignore };
/// A soil region's pores at the start: `saturated yes` fills them below waterLevel, `no`
/// leaves them empty, not given: an error if the soil is porous and lies under water.
enum class Saturation { Unset, Yes, No };

/// One entry of `regions`: what a Physical group becomes.
struct RegionSpec {
  std::string group;
  int line = 0;
  RegionUse use = RegionUse::Ignore;
  std::string material;                     // RegionUse::Material
  Vec3 velocity = Vec3::Zero();             // initial velocity, m/s
  std::string patch;                        // RegionUse::Wall
  int layers = 0;                           // boundary walls: layer count; 0 = not given
  Saturation saturated = Saturation::Unset; // RegionUse::Material, soil of a porous coupling
  int saturatedLine = 0;
};

struct GenerateSettings {
  std::string file;               // the dictionary, for messages
  std::filesystem::path geometry; // resolved against the case folder
  std::filesystem::path caseRoot; // the case folder (a wall's motion table is read against it)
  double dp = 0;                  // m
  int dpLine = 0;                 // for messages about dp
  int dimension = 2;
  LatticeType lattice = LatticeType::Square;
  Vec3 origin = Vec3::Zero();       // lattice origin, m
  double meshSize = 0;              // gmsh element size along boundaries, m; default 2 dp
  bool meshSizeGiven = false;       // false: sphGenerate chooses (automaticMeshSize)
  double hFactor = kDefaultHFactor; // h = hFactor dp (system/controlDict)
  KernelType kernel = KernelType::CubicSpline; // system/controlDict: the pore water's porosity
  // The still water's free surface, a height along -g (constant/g) from the origin: the
  // water's pressure is hydrostatic from it and saturated regions get pore water below it.
  std::optional<double> waterLevel;
  int waterLevelLine = 0;
  bool allowSystemCalls = false; // let the geometry run programs and read outside the case
  std::vector<RegionSpec> regions;
  std::vector<WallPatch> patches;

  const RegionSpec* find(const std::string& group) const;
  std::size_t patchIndex(const std::string& name) const;
  /// "file:line: regions/GROUP: " for messages about one region.
  std::string where(const RegionSpec& r) const;
  /// Whether a region asks for pore water (`saturated yes`).
  bool anySaturated() const;
};

/// Reads generateDict (relative paths against `caseRoot`) and checks every key, unknown
/// keys included. Throws InputError naming file, line and key.
GenerateSettings readGenerateSettings(const Dictionary& dict,
                                      const std::filesystem::path& caseRoot);

/// The entries of a dictionary written back in OpenFOAM syntax (for copied sub-dictionaries).
std::string dictionaryText(const Dictionary& dict, int indent);

} // namespace sph
