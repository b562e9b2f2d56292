#pragma once
// Builds small cases in code for tests: a rectangular tank of dummy-particle walls with a
// block of water in it, in hydrostatic equilibrium (generate/InitialState.hpp).
#include "core/ParticleSet.hpp"
#include "solver/CaseSetup.hpp"

#include <filesystem>
#include <string>

namespace sph::test {

struct TankSpec {
  double width = 1.0, height = 1.0;           // inner tank size, m
  double waterWidth = 1.0, waterHeight = 0.5; // water block at the left bottom corner, m
  double dp = 0.02;
  int layers = 3;
  double c0 = 20.0, rho0 = 1000.0, g = 9.81;
  double alpha = 0.02, delta = 0.1;
  std::string slip = "freeSlip";
  double endTime = 0.1, writeInterval = 0.05;
  std::string extraControl; // appended to controlDict
  // A soil block instead of water (Drucker-Prager, geostatic stress with K0 = nu / (1 - nu)).
  bool soil = false;
  double soilRho = 2100, E = 1e7, nu = 0.3, cohesion = 0, phi = 30, psi = 0;
  std::string soilExtra; // appended to the soil material
};

/// The particles of a tank (2D): water rows first, then wall layers, ids 0..N-1.
ParticleSet<2> tankParticles(const TankSpec& spec);

/// A fresh case folder with system/controlDict, constant/{materials,g,wallPatches},
/// 0/particles. Returns its path.
std::filesystem::path writeTankCase(const std::string& name, const TankSpec& spec);

/// The same case in memory (resolved, no case directory: the run writes nothing).
CaseSetup<2> tankSetup(const TankSpec& spec);

/// A fresh empty folder under the temporary directory.
std::filesystem::path freshFolder(const std::string& name);

void writeText(const std::filesystem::path& file, const std::string& text);

} // namespace sph::test
