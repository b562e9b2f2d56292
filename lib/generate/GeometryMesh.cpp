#include "generate/GeometryMesh.hpp"

#include "core/Error.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <set>

namespace sph {

namespace {

/// gmsh::initialize / finalize around one load; gmsh is quiet (General.Terminal 0) and reads
/// no user configuration (~/.gmshrc, ~/.gmsh-options: a generation depends on the case
/// alone). The FLTK library gmsh links writes ~/.fltk/fltk.org/fltk.prefs when asked for
/// its options; HOME names no folder during the session, so nothing is written outside the
/// case.
struct GmshSession {
  GmshSession() {
    if (const char* home = std::getenv("HOME")) home_ = home;
    setenv("HOME", "/dev/null", 1);
    try {
      gmsh::initialize(0, nullptr, false);
      gmsh::option::setNumber("General.Terminal", 0);
    } catch (...) {
      restoreHome();
      throw;
    }
  }
  ~GmshSession() {
    gmsh::finalize();
    restoreHome();
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

private:
  void restoreHome() const {
    if (home_)
      setenv("HOME", home_->c_str(), 1);
    else
      unsetenv("HOME");
  }
  std::optional<std::string> home_;
};

std::string lastGmshError() {
  std::string e;
  try {
    gmsh::logger::getLastError(e);
  } catch (...) {
  }
  return e.empty() ? "gmsh failed" : e;
}

/// Runs a gmsh call; whatever it throws becomes an InputError naming the file.
template <class F>
void gmshCall(const std::string& file, const std::string& what, F&& f) {
  try {
    f();
  } catch (const InputError&) {
    throw;
  } catch (...) {
    throw InputError(file + ": " + what + ": " + lastGmshError());
  }
}

/// Elements of size meshSize along the boundary, so that the meshed area matches the drawn
/// one on curved sides (chord error ~ meshSize^2 / 8R), growing to 16 meshSize inside: the
/// inside test only needs the boundary right, and a 1e6-particle domain then meshes in a
/// second instead of half a minute (a uniform mesh has ~ as many elements as particles).
void gradeMeshSize(int dim, double meshSize) {
  gmsh::vectorpair boundary;
  gmsh::model::getEntities(boundary, dim - 1);
  std::vector<double> tags;
  for (const auto& dt : boundary)
    tags.push_back(dt.second);
  double x0, y0, z0, x1, y1, z1;
  gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1);
  const double extent = std::max({x1 - x0, y1 - y0, z1 - z0});
  // Samples of each curve (surface side) for the distance: about one per boundary element.
  const double samples = std::clamp(extent / meshSize, 20.0, dim == 2 ? 1e5 : 300.0);
  const int distance = gmsh::model::mesh::field::add("Distance");
  gmsh::model::mesh::field::setNumbers(distance, dim == 2 ? "CurvesList" : "FacesList", tags);
  gmsh::model::mesh::field::setNumber(distance, "NumPointsPerCurve", samples);
  const int threshold = gmsh::model::mesh::field::add("Threshold");
  gmsh::model::mesh::field::setNumber(threshold, "InField", distance);
  gmsh::model::mesh::field::setNumber(threshold, "SizeMin", meshSize);
  gmsh::model::mesh::field::setNumber(threshold, "SizeMax", 16 * meshSize);
  gmsh::model::mesh::field::setNumber(threshold, "DistMin", meshSize);
  gmsh::model::mesh::field::setNumber(threshold, "DistMax", 32 * meshSize);
  gmsh::model::mesh::field::setAsBackgroundMesh(threshold);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeMax", 16 * meshSize);
  // HXT, gmsh's parallel Delaunay: a few times faster than the default for the same tets.
  if (dim == 3) gmsh::option::setNumber("Mesh.Algorithm3D", 10);
}

GeometryMesh readGmshMesh(const std::string& file, int dim);

/// A Physical group without its elements: name (its tag as text when it has none), dimension,
/// tag; `entities` gets the model entities it holds.
MeshGroup physicalGroup(int dim, int tag, std::vector<int>& entities) {
  MeshGroup g;
  gmsh::model::getPhysicalName(dim, tag, g.name);
  if (g.name.empty()) g.name = std::to_string(tag);
  g.dim = dim;
  g.tag = tag;
  g.nodesPerSimplex = dim + 1;
  gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
  return g;
}

/// The Physical groups measured by their entities' bounding boxes: an upper bound of a
/// straight curve's length (sum of its extents), a flat surface's area (sum of the box's
/// face areas), a volume.
GeometryMesh boundingBoxMeasures(const std::string& file, int dim) {
  GeometryMesh mesh;
  mesh.file = file;
  double x0, y0, z0, x1, y1, z1;
  gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1);
  mesh.nodes = {Vec3(x0, y0, z0), Vec3(x1, y1, z1)}; // the model's extent
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (const auto& [gdim, gtag] : groups) {
    if (gdim < 1 || gdim > dim) continue;
    std::vector<int> entities;
    MeshGroup g = physicalGroup(gdim, gtag, entities);
    for (int e : entities) {
      double x0, y0, z0, x1, y1, z1;
      gmsh::model::getBoundingBox(gdim, e, x0, y0, z0, x1, y1, z1);
      const double a = x1 - x0, b = y1 - y0, c = z1 - z0;
      g.measure += gdim == 1 ? a + b + c : gdim == 2 ? a * b + b * c + c * a : a * b * c;
    }
    mesh.groups.push_back(std::move(g));
  }
  return mesh;
}

/// The model meshed coarsely (elements 1/20 of its extent in 2D, 1/8 in 3D, whatever the
/// point sizes say),
/// for its groups' measures; the model is then read again, unmeshed. A model too fine for such
/// elements is measured by its groups' bounding boxes instead (an upper bound).
GeometryMesh surveyMesh(const std::string& file, int dim) {
  double x0, y0, z0, x1, y1, z1;
  gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1);
  const double size = std::max({x1 - x0, y1 - y0, z1 - z0}) / (dim == 2 ? 20 : 8);
  GeometryMesh coarse;
  try {
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
    gmsh::option::setNumber("Mesh.MeshSizeMin", size);
    gmsh::option::setNumber("Mesh.MeshSizeMax", size);
    gmsh::model::mesh::generate(dim);
    coarse = readGmshMesh(file, dim);
  } catch (...) {
    coarse = boundingBoxMeasures(file, dim);
  }
  // Opened afresh rather than the mesh cleared: an STL's triangles are its surface.
  gmsh::clear();
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
  gmsh::open(file);
  return coarse;
}

} // namespace

const char* entityName(int dim) {
  switch (dim) {
  case 0:
    return "point";
  case 1:
    return "curve";
  case 2:
    return "surface";
  default:
    return "volume";
  }
}

double simplexMeasure(const Vec3* c, int n) {
  if (n == 2) return (c[1] - c[0]).norm();
  if (n == 3) return 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
  return std::abs((c[1] - c[0]).dot((c[2] - c[0]).cross(c[3] - c[0]))) / 6.0;
}

const MeshGroup* GeometryMesh::find(const std::string& name) const {
  for (const MeshGroup& g : groups)
    if (g.name == name) return &g;
  return nullptr;
}

std::string GeometryMesh::groupList() const {
  std::string s;
  for (const MeshGroup& g : groups) {
    if (!s.empty()) s += ", ";
    s += g.name + " (" + entityName(g.dim) + ")";
  }
  return s.empty() ? "none" : s;
}

double automaticMeshSize(double dp, const GeometryMesh& survey, int dim) {
  if (survey.nodes.empty()) return 2 * dp;
  Vec3 lo = survey.nodes[0], hi = lo;
  for (const Vec3& x : survey.nodes) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double extent = (hi - lo).maxCoeff();
  return std::max(2 * dp, extent / (dim == 2 ? 1000.0 : 40.0));
}

GeometryMesh loadGeometryMesh(const std::filesystem::path& path, int dim, double meshSize,
                              const GeometrySurvey& survey) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) throw InputError(file + ": geometry file not found");
  if (!std::ifstream(path)) throw InputError(file + ": geometry file cannot be read");
  const bool meshed = path.extension() == ".msh";

  GmshSession session;
  gmshCall(file, "cannot open the geometry", [&] { gmsh::open(file); });
  if (meshed) {
    GeometryMesh mesh = readGmshMesh(file, dim);
    if (survey) survey(mesh);
    return mesh;
  }
  if (survey) {
    GeometryMesh coarse;
    gmshCall(file, "measuring the geometry", [&] { coarse = surveyMesh(file, dim); });
    meshSize = survey(coarse);
  }
  gmshCall(file, "setting the mesh size", [&] { gradeMeshSize(dim, meshSize); });
  gmshCall(file, "meshing failed", [&] { gmsh::model::mesh::generate(dim); });
  return readGmshMesh(file, dim);
}

namespace {

GeometryMesh readGmshMesh(const std::string& file, int dim) {
  GeometryMesh mesh;
  mesh.file = file;
  // Nodes: gmsh tags -> dense indices.
  std::vector<std::size_t> nodeTags;
  std::vector<double> coord, param;
  gmshCall(file, "reading the mesh nodes",
           [&] { gmsh::model::mesh::getNodes(nodeTags, coord, param, -1, -1, true, false); });
  std::map<std::size_t, std::size_t> index;
  mesh.nodes.reserve(nodeTags.size());
  for (std::size_t i = 0; i < nodeTags.size(); ++i) {
    if (index.emplace(nodeTags[i], mesh.nodes.size()).second)
      mesh.nodes.emplace_back(coord[3 * i], coord[3 * i + 1], coord[3 * i + 2]);
  }

  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  std::set<int> grouped; // top-dimension entities that some group holds
  for (const auto& [gdim, gtag] : groups) {
    if (gdim < 1 || gdim > dim) continue;
    std::vector<int> entities;
    MeshGroup g = physicalGroup(gdim, gtag, entities);
    for (int e : entities) {
      if (gdim == dim) grouped.insert(e);
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> elemTags, elemNodes;
      gmshCall(file, "reading the elements of " + g.name,
               [&] { gmsh::model::mesh::getElements(types, elemTags, elemNodes, gdim, e); });
      for (std::size_t t = 0; t < types.size(); ++t) {
        std::string typeName;
        int edim = 0, order = 0, numNodes = 0, primary = 0;
        std::vector<double> local;
        gmsh::model::mesh::getElementProperties(types[t], typeName, edim, order, numNodes, local,
                                                primary);
        if (edim != gdim) continue;
        const bool simplex = primary == gdim + 1;
        const bool quad = gdim == 2 && primary == 4;
        if (!simplex && !quad)
          throw InputError(file + ": Physical group " + g.name + " has elements of type '" +
                           typeName + "'; only triangles, quadrangles and tetrahedra are read");
        auto node = [&](std::size_t el, int k) {
          const auto it = index.find(elemNodes[t][el * numNodes + k]);
          if (it == index.end()) throw InputError(file + ": element refers to an unknown node");
          return it->second;
        };
        const std::size_t n = elemTags[t].size();
        for (std::size_t el = 0; el < n; ++el) {
          if (simplex) {
            for (int k = 0; k < primary; ++k)
              g.simplices.push_back(node(el, k));
          } else { // quadrangle 0123 -> triangles 012, 023
            for (int k : {0, 1, 2, 0, 2, 3})
              g.simplices.push_back(node(el, k));
          }
        }
      }
    }
    for (std::size_t s = 0; s < g.size(); ++s) {
      Vec3 c[4];
      for (int k = 0; k < g.nodesPerSimplex; ++k)
        c[k] = mesh.nodes[g.simplices[s * g.nodesPerSimplex + k]];
      g.measure += simplexMeasure(c, g.nodesPerSimplex);
    }
    mesh.groups.push_back(std::move(g));
  }

  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities, dim);
  if (!groups.empty())
    for (const auto& [edim, etag] : entities)
      if (!grouped.count(etag))
        mesh.unassigned.push_back(std::string(entityName(edim)) + " " + std::to_string(etag));
  return mesh;
}

} // namespace

} // namespace sph
