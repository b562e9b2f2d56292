// sphGenerate: particles from a gmsh geometry (share/docs/sphGenerate.md).
//
// Reads system/generateDict, constant/materials, constant/g and (for hFactor)
// system/controlDict; writes 0/particles and constant/wallPatches. Everything is built in
// memory first, so a bad input leaves the case as it was.
#include "core/Error.hpp"
#include "core/MemoryBudget.hpp"
#include "generate/GenerateSettings.hpp"
#include "generate/GenerationEstimate.hpp"
#include "generate/GenerationProgress.hpp"
#include "generate/GeometryFileCheck.hpp"
#include "generate/GeometryMesh.hpp"
#include "generate/ParticleGenerator.hpp"
#include "io/CaseDirectory.hpp"
#include "io/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "io/ToolCommandLine.hpp"
#include "materials/MaterialTable.hpp"
#include "solver/RunControl.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

using namespace sph;

namespace {

/// SPH_ALLOW_SYSTEM_CALLS=1 (or yes, on, true): the user's own machine, own geometry files.
bool environmentAllowsSystemCalls() {
  const char* v = std::getenv("SPH_ALLOW_SYSTEM_CALLS");
  if (!v) return false;
  for (const char* yes : {"1", "yes", "on", "true"})
    if (std::strcmp(v, yes) == 0) return true;
  return false;
}

std::string shortNumber(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

std::string saturatedNeedsDp(const GenerateSettings& s) {
  return "the saturated regions of " + s.file + " need 'dp " + shortNumber(s.dp) +
         ";' in system/controlDict (pore water has the mass eps rho_w dp^dim, so the solver "
         "cannot infer dp from the masses)";
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

template <int Dim>
int generate(const CaseDirectory& c, const GenerateSettings& s, const MaterialTable& materials,
             bool force) {
  const auto g = Dictionary::fromFile(c.constantFile("g")).get<Vec<Dim>>("g");
  guardGeometry(s.geometry, c.root(), s.allowSystemCalls || environmentAllowsSystemCalls(), s.file,
                std::cout);
  auto progress = std::make_unique<GenerationProgress>(std::cout);
  progress->stage("meshing");
  const auto start = std::chrono::steady_clock::now();
  double surveyTime = 0, meshSize = s.meshSize;
  const GeometryMesh mesh =
      loadGeometryMesh(s.geometry, Dim, s.meshSize, [&](const GeometryMesh& survey) {
        surveyTime = seconds(start);
        const GenerationEstimate e = estimateGeneration(s, survey, Dim);
        const double available = availableMemoryBytes();
        std::printf("estimate: %s of %s available\n", estimateText(e).c_str(),
                    bytesText(available).c_str());
        std::fflush(stdout);
        if (!force) requireGenerationFits(e, s, available);
        meshSize = s.meshSizeGiven ? s.meshSize : automaticMeshSize(s.dp, survey, Dim);
        return meshSize;
      });
  const double meshTime = seconds(start);
  const Generation<Dim> result = generateParticles<Dim>(s, mesh, materials, g, progress.get());
  const double fillTime = seconds(start) - meshTime;

  progress->stage("writing");
  const std::filesystem::path out = c.timePath(0) / "particles";
  writeParticles<Dim>(out, result.particles, 0.0, 0);
  writeFileAtomically(c.constantFile("wallPatches"), wallPatchesText(s));
  progress.reset(); // its lines end before the summary
  std::cout << summaryText(result.summary, Dim);
  std::printf("meshed %s in %.2f s (survey %.2f s, elements of %.3g m along boundaries), "
              "particles in %.2f s, written in %.2f s; wrote %s and %s\n",
              s.geometry.string().c_str(), meshTime, surveyTime, meshSize, fillTime,
              seconds(start) - meshTime - fillTime, out.string().c_str(),
              c.constantFile("wallPatches").string().c_str());
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return runTool("sphGenerate", [&] {
    ToolCommandLine cl("sphGenerate",
                       "Fills the Physical groups of a gmsh geometry with particles "
                       "(system/generateDict -> 0/particles, constant/wallPatches).");
    cl.addOptions()("force", "generate even when the estimate exceeds the available memory");
    if (!cl.parse(argc, argv)) return 0;
    const CaseDirectory c = cl.caseDirectory();
    const Dictionary dict = Dictionary::fromFile(c.systemFile("generateDict"));
    GenerateSettings s = readGenerateSettings(dict, c.root());
    if (std::filesystem::exists(c.systemFile("controlDict"))) {
      const Dictionary control = Dictionary::fromFile(c.systemFile("controlDict"));
      const RunControl run = RunControl::kernelFromDictionary(control); // as sphSolve reads them
      s.hFactor = run.hFactor;
      s.kernel = run.kernel;
      if (run.dimension != 0 && run.dimension != s.dimension)
        control.error("dimension", "is " + std::to_string(run.dimension) + " but " + s.file +
                                       " says dimension " + std::to_string(s.dimension));
      // Pore water has the mass eps rho_w V, not rho_w V: the solver cannot take dp from the
      // masses (share/docs/materials.md, interactions).
      if (s.anySaturated() && run.dp == 0)
        throw InputError(c.systemFile("controlDict").string() +
                         ": missing key 'dp': " + saturatedNeedsDp(s));
      if (s.anySaturated() && std::abs(run.dp - s.dp) > 1e-9 * s.dp)
        control.error("dp", "is " + shortNumber(run.dp) + " m; " + saturatedNeedsDp(s));
    } else if (s.anySaturated()) {
      throw InputError(c.systemFile("controlDict").string() + ": missing; " + saturatedNeedsDp(s));
    }
    const MaterialTable materials = MaterialTable::fromFile(c.constantFile("materials"));
    const bool force = cl.has("force");
    return s.dimension == 2 ? generate<2>(c, s, materials, force)
                            : generate<3>(c, s, materials, force);
  });
}
