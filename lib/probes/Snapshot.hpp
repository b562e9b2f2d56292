#pragma once
// Particle snapshots as PNG (gnuplot): each particle a disc of diameter dp, coloured by phase
// or by a field with a colour bar, walls grey, optional profile lines overlaid.
//
//   snapshots { times (0 0.5 1); colour phase; lines "reference/profile.csv";
//               window { min (-1 0); max (3 0.8); } }
//
// colour: phase | pressure (Pa) | plasticStrain (-) | speed (|U|, m/s). lines: a CSV of x y
// points, a blank line between polylines. window: the part drawn (x and the vertical, m), the
// whole set without it. 3D cases are drawn as their x-z projection.
// Writes postProcessing/snapshots/<time>_<colour>.png (with its .dat and .gp).
#include "core/ParticleSet.hpp"

#include <array>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace sph {

class Dictionary;

struct SnapshotSettings {
  std::vector<double> times; // empty: the times selected on the command line
  std::string colour = "phase";
  std::optional<std::filesystem::path> lines; // CSV, relative to the case
  // The drawn window (x, vertical), min below max; none: every particle.
  std::optional<std::array<double, 4>> window; // xmin, ymin, xmax, ymax
  static SnapshotSettings fromDictionary(const Dictionary& dict,
                                         const std::filesystem::path& caseRoot);
  static const std::vector<std::string>& colours();
};

/// Draws one snapshot; returns the PNG path (made only when gnuplot ran).
template <int Dim>
std::filesystem::path drawSnapshot(const ParticleSet<Dim>& p, double time, double dp,
                                   const SnapshotSettings& settings,
                                   const std::filesystem::path& folder, std::ostream& log);

} // namespace sph
