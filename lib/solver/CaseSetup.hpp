#pragma once
// A case as the solver takes it: the run control, gravity, the materials, the wall patches and
// the start particles, and what follows from them: the phase table, dp, h and the domain.
// readCase() is the one reader of a case directory's system/controlDict, constant/g,
// constant/materials and constant/wallPatches for a run; a test or a tool builds a CaseSetup
// in memory instead and calls resolveCase().
#include "core/ParticleSet.hpp"
#include "io/CaseDirectory.hpp"
#include "io/Dictionary.hpp"
#include "materials/MaterialTable.hpp"
#include "physics/PhaseConstants.hpp"
#include "solver/RunControl.hpp"
#include "walls/WallPatch.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sph {

template <int Dim>
struct CaseSetup {
  using VecD = Vec<Dim>;

  // What the case gives.
  std::optional<CaseDirectory> caseDir; // where the run writes; none: a run that writes nothing
  std::string controlFile = "system/controlDict"; // named in messages about its keys
  RunControl control;
  VecD g = VecD::Zero();
  MaterialTable materials;
  std::vector<WallPatch<Dim>> patches;
  ParticleSet<Dim> particles;
  double time = 0.0; // of the start particles
  long step = 0;
  std::optional<Dictionary> functions; // controlDict's functions { }, made by the run

  // What follows (resolveCase).
  PhaseTable phases; // by the particles' material ids
  double dp = 0.0, h = 0.0;
  VecD domainLo = VecD::Zero(), domainHi = VecD::Zero();
  double maxNu = 0.0;         // the largest laminar viscosity of the materials
  double leastPorosity = 1.0; // of the porous soils
  bool movingWalls = false, hasSoil = false;
  bool soilAndWater = false; // both among the particles: the interface pass runs
  bool porous = false;       // and a soil is porous: the porosity and porous flow passes run
  bool bedFriction = false;  // a wall patch has Coulomb friction for soil
};

/// Reads the case's dictionaries and the start time's particles (startFrom), then
/// resolveCase. Every input error is an InputError naming the file and key.
template <int Dim>
CaseSetup<Dim> readCase(const CaseDirectory& caseDir);

/// readCase without the particles: the dictionaries alone (the dimension checked against
/// Dim, that of the particle file the caller read). A parallel run reads its processor's
/// particles itself (parallel/ParallelRun.hpp).
template <int Dim>
CaseSetup<Dim> readCaseSettings(const CaseDirectory& caseDir);

/// The domain a case without controlDict's takes from its particles' bounding box [lo, hi]:
/// grown by half its size and four supports (h the smoothing length).
template <int Dim>
void growDomain(Vec<Dim>& lo, Vec<Dim>& hi, double h);

/// The phase table from the materials and the particles' material names (a wall material
/// wall:<patch> names a wall patch; a patch not recorded is a fixed free-slip wall), the
/// check that every particle's role matches its material, dp (controlDict's, or from the
/// particle volumes), h = hFactor dp, and the domain (controlDict's, or the particles'
/// bounding box grown by half its size and four supports). InputError on a mismatch.
template <int Dim>
void resolveCase(CaseSetup<Dim>& setup);

/// Every soil material's strength reduced by the factor srf (eq. 14), the phases resolved
/// again: the trials of sphSafetyFactor.
template <int Dim>
void setStrengthReduction(CaseSetup<Dim>& setup, double srf);

/// The spacing dp of a case: controlDict's, or from the particle volumes m / rho_ref of the
/// materials (core/ParticleSpacing.hpp); 0 when neither gives one.
template <int Dim>
double caseSpacing(const RunControl& control, const ParticleSet<Dim>& p,
                   const MaterialTable& materials);

/// The time directory a run starts from: startFrom latestTime or startTime (InputError when
/// it has no particles).
TimeDirectory startTimeDirectory(const CaseDirectory& caseDir, const RunControl& control);
/// The dimension of the start time's particle file.
int caseDimension(const CaseDirectory& caseDir);

} // namespace sph
