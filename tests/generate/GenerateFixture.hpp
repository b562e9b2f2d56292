#pragma once
// Small generateDict cases written into a temporary folder: a .geo, constant/materials and
// the dictionary, generated in memory as sphGenerate does.
#include "generate/GenerateSettings.hpp"
#include "generate/GeometryMesh.hpp"
#include "generate/ParticleGenerator.hpp"
#include "io/Dictionary.hpp"
#include "materials/MaterialTable.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace sph::test {

inline const char* generateMaterials = R"(
water { type water; rho0 1000; c0 30; }
sand  { type druckerPrager; rho 2000; E 1e6; nu 0.3; phi 30; K0 0.5; }
)";

class GenerateCase {
public:
  explicit GenerateCase(const std::string& name)
      : root_(std::filesystem::temp_directory_path() /
              ("sph-generate-" + std::to_string(::getpid()) + "-" + name)) {
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "geometry");
  }
  ~GenerateCase() { std::filesystem::remove_all(root_); }

  const std::filesystem::path& root() const { return root_; }
  void write(const std::string& file, const std::string& text) const {
    std::filesystem::create_directories((root_ / file).parent_path());
    std::ofstream(root_ / file) << text;
  }

  GenerateSettings settings(const std::string& dict) const {
    const Dictionary d = Dictionary::fromString(dict, "system/generateDict");
    return readGenerateSettings(d, root_);
  }

  /// Writes `geo` as geometry/case.geo and generates from `dict`.
  template <int Dim>
  Generation<Dim> generate(const std::string& geo, const std::string& dict,
                           const Vec<Dim>& g = gravity<Dim>(), GeometryMesh* meshOut = nullptr,
                           const std::string& materialsText = generateMaterials) const {
    write("geometry/case.geo", geo);
    const GenerateSettings s = settings(dict);
    const GeometryMesh mesh = loadGeometryMesh(s.geometry, Dim, s.meshSize);
    const MaterialTable materials =
        MaterialTable::fromDictionary(Dictionary::fromString(materialsText, "materials"));
    if (meshOut) *meshOut = mesh;
    return generateParticles<Dim>(s, mesh, materials, g);
  }

  template <int Dim>
  static Vec<Dim> gravity() {
    Vec<Dim> g = Vec<Dim>::Zero();
    g[Dim - 1] = -9.81;
    return g;
  }

private:
  std::filesystem::path root_;
};

/// A rectangle [x0, x1] x [y0, y1] as gmsh .geo lines, with Physical Surface `name` and its
/// four sides as Physical Curve `name`Sides when `sides`. Point tags start at `first`.
inline std::string geoRectangle(const std::string& name, double x0, double y0, double x1, double y1,
                                int first = 1, bool sides = false) {
  auto n = [&](int k) { return std::to_string(first + k); };
  std::string s;
  s += "Point(" + n(0) + ") = {" + std::to_string(x0) + ", " + std::to_string(y0) + ", 0};\n";
  s += "Point(" + n(1) + ") = {" + std::to_string(x1) + ", " + std::to_string(y0) + ", 0};\n";
  s += "Point(" + n(2) + ") = {" + std::to_string(x1) + ", " + std::to_string(y1) + ", 0};\n";
  s += "Point(" + n(3) + ") = {" + std::to_string(x0) + ", " + std::to_string(y1) + ", 0};\n";
  for (int k = 0; k < 4; ++k)
    s += "Line(" + n(k) + ") = {" + n(k) + ", " + n((k + 1) % 4) + "};\n";
  s += "Curve Loop(" + n(0) + ") = {" + n(0) + ", " + n(1) + ", " + n(2) + ", " + n(3) + "};\n";
  s += "Plane Surface(" + n(0) + ") = {" + n(0) + "};\n";
  s += "Physical Surface(\"" + name + "\") = {" + n(0) + "};\n";
  if (sides)
    s += "Physical Curve(\"" + name + "Sides\") = {" + n(0) + ", " + n(1) + ", " + n(2) + ", " +
         n(3) + "};\n";
  return s;
}

} // namespace sph::test
