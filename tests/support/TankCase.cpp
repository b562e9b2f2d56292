#include "support/TankCase.hpp"

#include "io/Dictionary.hpp"
#include "io/ParticleFile.hpp"
#include "materials/TaitEOS.hpp"
#include "support/InMemoryCase.hpp"

#include <cstdlib>
#include <fstream>
#include <unistd.h>
#include <vector>

namespace sph::test {

namespace {

/// The folders freshFolder made in this process, removed when it exits (each test runs in its
/// own process under ctest) unless SPH_KEEP_TEST_FOLDERS is set, to look at a failure.
std::vector<std::filesystem::path>& createdFolders() {
  static std::vector<std::filesystem::path> folders;
  static const bool registered = std::atexit([] {
                                   if (std::getenv("SPH_KEEP_TEST_FOLDERS")) return;
                                   for (const auto& dir : createdFolders()) {
                                     std::error_code ignored;
                                     std::filesystem::remove_all(dir, ignored);
                                   }
                                 }) == 0;
  (void)registered;
  return folders;
}

} // namespace

std::filesystem::path freshFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sph-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  createdFolders().push_back(dir);
  return dir;
}

void writeText(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

ParticleSet<2> tankParticles(const TankSpec& s) {
  ParticleSet<2> p;
  p.materialNames = {s.soil ? "soil" : "water", "wall:tank"};
  const double K0 = s.nu / (1.0 - s.nu);
  const TaitEOS eos{s.rho0, s.c0, 7.0};
  const int nx = static_cast<int>(std::lround(s.waterWidth / s.dp));
  const int ny = static_cast<int>(std::lround(s.waterHeight / s.dp));
  const auto add = [&](double x, double y, Role role) {
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.position[i] = Vec<2>(x, y);
    if (role == Role::Water && s.soil) role = Role::Soil;
    p.role[i] = role;
    p.material[i] = role == Role::Wall ? 1 : 0;
    p.mass[i] = (s.soil ? s.soilRho : s.rho0) * s.dp * s.dp; // walls: the first material's rho
    p.id[i] = i;
    const double depth = std::max(s.waterHeight - y, 0.0);
    const double pressure = role == Role::Wall ? 0.0 : s.rho0 * s.g * depth;
    p.pressure[i] = pressure;
    p.density[i] = role == Role::Wall ? s.rho0 : eos.density(pressure);
    // The mass of the compressed water the lattice cell holds, so that m / rho = dp^2.
    if (role != Role::Wall) p.mass[i] = p.density[i] * s.dp * s.dp;
    if (role == Role::Soil) { // geostatic: sigma_v = -rho g d, sigma_h = sigma_zz = K0 sigma_v
      const double sv = -s.soilRho * s.g * depth;
      p.density[i] = s.soilRho;
      p.mass[i] = s.soilRho * s.dp * s.dp;
      p.stress[i] = SymTensor{{K0 * sv, sv, K0 * sv, 0, 0, 0}};
      p.pressure[i] = -p.stress[i].trace() / 3.0;
    } else {
      p.stress[i] = SymTensor{{-pressure, -pressure, -pressure, 0, 0, 0}};
    }
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      add((i + 0.5) * s.dp, (j + 0.5) * s.dp, Role::Water);
  // Walls: bottom, left and right, `layers` thick, outside [0, width] x [0, height].
  const int wx = static_cast<int>(std::lround(s.width / s.dp));
  const int wy = static_cast<int>(std::lround(s.height / s.dp));
  for (int l = 0; l < s.layers; ++l) {
    const double off = (l + 0.5) * s.dp;
    for (int i = -s.layers; i < wx + s.layers; ++i)
      add((i + 0.5) * s.dp, -off, Role::Wall);
    for (int j = 0; j < wy; ++j) {
      add(-off, (j + 0.5) * s.dp, Role::Wall);
      add(s.width + off, (j + 0.5) * s.dp, Role::Wall);
    }
  }
  p.owned = p.size();
  return p;
}

namespace {

std::string controlText(const TankSpec& s) {
  return "endTime " + std::to_string(s.endTime) + ";\nwriteInterval " +
         std::to_string(s.writeInterval) + ";\nlogInterval 1000;\n" + s.extraControl + "\n";
}

std::string materialsText(const TankSpec& s) {
  if (s.soil)
    return "soil { type druckerPrager; rho " + std::to_string(s.soilRho) + "; E " +
           std::to_string(s.E) + "; nu " + std::to_string(s.nu) + "; c " +
           std::to_string(s.cohesion) + "; phi " + std::to_string(s.phi) + "; psi " +
           std::to_string(s.psi) + "; " + s.soilExtra + " }\n";
  return "water { type water; rho0 " + std::to_string(s.rho0) + "; c0 " + std::to_string(s.c0) +
         "; viscosity { alpha " + std::to_string(s.alpha) + "; } densityDiffusion { delta " +
         std::to_string(s.delta) + "; } }\n";
}

} // namespace

std::filesystem::path writeTankCase(const std::string& name, const TankSpec& s) {
  const auto dir = freshFolder(name);
  writeText(dir / "system/controlDict", controlText(s));
  writeText(dir / "constant/g", "g (0 " + std::to_string(-s.g) + ");\n");
  writeText(dir / "constant/materials", materialsText(s));
  writeText(dir / "constant/wallPatches", "tank { slip " + s.slip + "; }\n");
  writeParticles<2>(dir / "0/particles", tankParticles(s), 0.0, 0);
  return dir;
}

CaseSetup<2> tankSetup(const TankSpec& s) {
  CaseSetup<2> c = inMemoryCase<2>(tankParticles(s), materialsText(s), Vec<2>(0.0, -s.g));
  const Dictionary control = Dictionary::fromString(controlText(s), "controlDict");
  c.control = RunControl::fromDictionary(control);
  control.checkUnknownKeys();
  c.patches.push_back(WallPatch<2>::fromDictionary(
      "tank", Dictionary::fromString("slip " + s.slip + ";"), std::filesystem::path(".")));
  resolveCase(c);
  return c;
}

} // namespace sph::test
