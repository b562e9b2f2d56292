#pragma once
// system/decomposeParDict: how sphDecompose splits a case into subdomains, OpenFOAM's file
// (keys: share/docs/sphDecompose.md).
//
//   numberOfSubdomains 4;
//   method             rcb;                              // rcb | hsfc (Zoltan's)
//   weights            { water 1; soil 1.3; wall 0.3; wallFar 0.04; }  // cost by kind
//   balance            { interval 100; threshold 1.1; }  // the solver's rebalancing
#include "core/Types.hpp"

#include <array>
#include <filesystem>
#include <string>

namespace sph {

class Dictionary;

enum class PartitionMethod { RecursiveCoordinateBisection, HilbertSpaceFillingCurve };

/// The keyword of decomposeParDict's `method` ("rcb", "hsfc").
std::string methodName(PartitionMethod method);

/// The cost of one particle of each kind, indexed by Role (water, soil, wall). A wall particle
/// costs `wall` where its cell's 3^D block holds water or soil and `wallFar` where it holds
/// none: the wall pass skips those (parallel/WallsBesideFluid.hpp).
struct KindWeights {
  /// A far wall's cost in water particles: its skip in the wall pass and its share of the
  /// passes over every particle (share/docs/parallel.md, "Why kind weights").
  static constexpr double kWallFar = 0.04;
  std::array<double, 3> byRole{1.0, 1.0, 1.0};
  double wallFar = kWallFar;
  double operator[](Role r) const { return byRole[static_cast<std::size_t>(r)]; }
  /// A particle's weight; fluidNear: its cell's 3^D block holds water or soil.
  double of(Role r, bool fluidNear) const {
    return r == Role::Wall && !fluidNear ? wallFar : (*this)[r];
  }
};

struct DecomposeSettings {
  int numberOfSubdomains = 0;
  PartitionMethod method = PartitionMethod::RecursiveCoordinateBisection;
  KindWeights weights;
  // The parallel solver's rebalancing (share/docs/parallel.md, "Rebalancing"), on when the
  // dictionary has a balance { } block: every `balanceInterval` steps it repartitions when the
  // largest subdomain's weight over the mean exceeds the threshold.
  bool rebalance = false;
  long balanceInterval = 100;
  double balanceThreshold = 1.1;

  /// Reads and checks every key (InputError naming file, line and key).
  static DecomposeSettings fromDictionary(const Dictionary& dict);
  static DecomposeSettings fromFile(const std::filesystem::path& file);
};

} // namespace sph
