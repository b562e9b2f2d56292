#pragma once
// sphGenerate's work, in memory: Physical groups -> particles with their initial state
// (share/docs/sphGenerate.md). Nothing is written here, so bad input leaves no file behind.
//
//   1. every group of generateDict exists, every region group of the geometry is mapped;
//   2. region groups are filled with lattice points inside their mesh (RegionClassifier);
//   3. boundary groups get wall layers outside the fluid (WallLayers), as thick as the
//      kernel support 2h = 2 hFactor dp;
//   4. masses rho * cell volume, velocities, pore water in saturated regions (PoreWater),
//      hydrostatic / geostatic state (InitialState).
#include "core/ParticleSet.hpp"
#include "generate/GenerateSettings.hpp"
#include "generate/GenerationProgress.hpp"
#include "generate/GeometryMesh.hpp"
#include "materials/MaterialTable.hpp"

#include <string>
#include <vector>

namespace sph {

/// One line of the summary: a group of generateDict and what it became.
struct RegionSummary {
  std::string group;
  std::string what; // material name, or "wall:PATCH"
  Role role = Role::Water;
  bool layered = false; // wall layers along a boundary group (no area of its own)
  std::size_t count = 0;
  double mass = 0;           // kg (kg/m in 2D)
  double volume = 0;         // count * cell volume, m^3 (m^2 in 2D)
  double geometryVolume = 0; // the group's meshed area / volume
  bool pores = false;        // the pore water of a saturated region (on its lattice points)
};

template <int Dim>
struct Generation {
  ParticleSet<Dim> particles;
  std::vector<RegionSummary> summary;
};

/// Throws InputError naming the group or file for every bad input of
/// share/docs/sphGenerate.md ("Errors").
/// `progress`, when given, hears the stages (filling, walls) and the fill's fraction done.
template <int Dim>
Generation<Dim> generateParticles(const GenerateSettings& settings, const GeometryMesh& mesh,
                                  const MaterialTable& materials, const Vec<Dim>& g,
                                  GenerationProgress* progress = nullptr);

/// Material names of the particle file: the materials of constant/materials (same ids),
/// then one "wall:PATCH" per wall patch.
std::vector<std::string> particleMaterialNames(const GenerateSettings& settings,
                                               const MaterialTable& materials);

/// "61859 water, 2299 soil, 15966 boundary particles" and one line per region.
std::string summaryText(const std::vector<RegionSummary>& summary, int dim);

/// constant/wallPatches: one sub-dictionary per patch (slip, frictionAngle, motion).
std::string wallPatchesText(const GenerateSettings& settings);

} // namespace sph
