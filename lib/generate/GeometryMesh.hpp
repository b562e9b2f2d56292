#pragma once
// A gmsh geometry (.geo or .msh) reduced to what particle generation needs: the nodes and
// the linear simplices of every Physical group (share/docs/sphGenerate.md, "Geometry").
//
// Regions (Physical Surface in 2D, Physical Volume in 3D) become triangles or tetrahedra;
// boundary groups (Physical Curve in 2D, Physical Surface in 3D) become segments or
// triangles. Quadrilaterals are split into two triangles. After loading, nothing refers to
// gmsh any more, so the rest of the generator is plain geometry and testable on its own.
#include "core/Types.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace sph {

struct MeshGroup {
  std::string name; // the Physical name; the tag as text when the group has no name
  int dim = 0;      // 1 curve, 2 surface, 3 volume
  int tag = 0;
  int nodesPerSimplex = 0;            // dim + 1
  std::vector<std::size_t> simplices; // node indices, nodesPerSimplex per simplex
  double measure = 0;                 // summed length / area / volume of the simplices

  std::size_t size() const { return nodesPerSimplex ? simplices.size() / nodesPerSimplex : 0; }
};

struct GeometryMesh {
  std::string file;                    // as given, for messages
  std::vector<Vec3> nodes;             // m
  std::vector<MeshGroup> groups;       // Physical groups of dimension >= 1
  std::vector<std::string> unassigned; // "surface 4": top-dimension entities in no group

  const MeshGroup* find(const std::string& name) const;
  /// "a (surface), b (curve)" for messages.
  std::string groupList() const;
};

/// Called with the model meshed coarsely (or the .msh itself) before the geometry is meshed
/// for particles, so that a caller can refuse work too large before it starts (from the
/// groups' measures) and choose the element size: it returns the size to mesh with (ignored
/// for a .msh). Groups carry names, dimensions and measures; nodes span the model.
using GeometrySurvey = std::function<double(const GeometryMesh& survey)>;

/// Opens `file` with the gmsh C++ API, meshes a .geo in `dim` dimensions with element size
/// at most `meshSize` (a .msh is taken as meshed) and returns its Physical groups. Any gmsh
/// failure, a missing file or a mesh without elements is an InputError naming the file.
/// `survey`, when given, sees the groups' measures first and may throw.
GeometryMesh loadGeometryMesh(const std::filesystem::path& file, int dim, double meshSize,
                              const GeometrySurvey& survey = {});

/// The element size along boundaries when generateDict gives none: 2 dp, but no finer than
/// the model's extent / 1000 in 2D, / 40 in 3D. The mesh only tells which region a lattice
/// point lies in, exactly along flat sides whatever its size, so it need not follow dp; a
/// mesh at 2 dp has as many elements as a fraction of the particles and costs more than the
/// fill (share/docs/sphGenerate.md, "Performance").
double automaticMeshSize(double dp, const GeometryMesh& survey, int dim);

/// Length, area or volume of the simplex with `n` = dim + 1 corners.
double simplexMeasure(const Vec3* corners, int n);

/// "curve", "surface", "volume".
const char* entityName(int dim);

} // namespace sph
