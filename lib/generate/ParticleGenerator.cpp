#include "generate/ParticleGenerator.hpp"

#include "core/Error.hpp"
#include "generate/InitialState.hpp"
#include "generate/Lattice.hpp"
#include "generate/MovingWallRest.hpp"
#include "generate/PointHash.hpp"
#include "generate/PoreWater.hpp"
#include "generate/RegionClassifier.hpp"
#include "generate/WallLayers.hpp"
#include "io/Dictionary.hpp"
#include "walls/PrescribedMotion.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace sph {

namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

template <int Dim>
std::string at(const Vec<Dim>& p) {
  std::string s = "(";
  for (int k = 0; k < Dim; ++k)
    s += (k ? " " : "") + num(p[k]);
  return s + ")";
}

/// A filled region: a group of dimension Dim with its spec.
struct Filled {
  const RegionSpec* spec;
  const MeshGroup* group;
  std::uint16_t material; // particle file material id
  Role role;
  double rho;
};

/// Boundary facets of a region's mesh (facets that one simplex holds), with the unit normal
/// pointing out of the region, for the wall thickness check.
template <int Dim>
std::vector<std::pair<Vec<Dim>, Vec<Dim>>> boundaryFacets(const std::vector<Vec3>& nodes,
                                                          const MeshGroup& g) {
  constexpr int n = Dim + 1;
  using Key = std::array<std::size_t, Dim>;
  std::vector<std::pair<Key, std::size_t>> facets;
  for (std::size_t s = 0; s < g.size(); ++s)
    for (int k = 0; k < n; ++k) {
      Key key;
      int m = 0;
      for (int q = 0; q < n; ++q)
        if (q != k) key[m++] = g.simplices[s * n + q];
      std::sort(key.begin(), key.end());
      facets.emplace_back(key, s * n + k);
    }
  std::sort(facets.begin(), facets.end());
  std::vector<std::pair<Vec<Dim>, Vec<Dim>>> out;
  for (std::size_t i = 0; i < facets.size();) {
    std::size_t j = i;
    while (j < facets.size() && facets[j].first == facets[i].first)
      ++j;
    if (j - i == 1) {
      const Key& key = facets[i].first;
      const Vec<Dim> opposite = nodes[g.simplices[facets[i].second]].template head<Dim>();
      Vec<Dim> c = Vec<Dim>::Zero(), normal;
      for (std::size_t v : key)
        c += nodes[v].template head<Dim>() / double(Dim);
      if constexpr (Dim == 2) {
        const Vec<2> t = nodes[key[1]].template head<2>() - nodes[key[0]].template head<2>();
        normal = Vec<2>(-t.y(), t.x());
      } else {
        normal = (nodes[key[1]] - nodes[key[0]]).cross(nodes[key[2]] - nodes[key[0]]);
      }
      if (normal.norm() > 0) {
        normal.normalize();
        if ((opposite - c).dot(normal) > 0) normal = -normal;
        out.emplace_back(c, normal);
      }
    }
    i = j;
  }
  return out;
}

/// The pore water of one saturated region: particles [begin, end) of the set.
struct PoreRegion {
  std::size_t region, begin, end;
  std::uint16_t water;
};

/// "generateDict:LINE: regions/GROUP: key 'saturated': ".
std::string saturatedAt(const GenerateSettings& s, const RegionSpec& r) {
  return s.file + ":" + std::to_string(r.saturatedLine) + ": regions/" + r.group +
         ": key 'saturated': ";
}

/// Checks `saturated` and `waterLevel` against the materials and the particles (the regions'
/// particles first, in region order as `filled`), then appends a water particle at each
/// particle of a saturated region below waterLevel (share/docs/sphGenerate.md, "Pore water").
template <int Dim>
std::vector<PoreRegion>
addPoreWater(ParticleSet<Dim>& p, const GenerateSettings& s, const std::vector<Filled>& filled,
             const std::vector<int>& regionOf, const MaterialTable& materials, const Vec<Dim>& g) {
  const double dp = s.dp;
  const std::string levelAt =
      s.file + ":" + std::to_string(s.waterLevelLine) + ": key 'waterLevel': ";
  const Vec<Dim> up = g.norm() > 0 ? Vec<Dim>(-g / g.norm()) : Vec<Dim>::Zero();
  if (s.waterLevel) {
    if (g.norm() == 0)
      throw InputError(levelAt + "a still water's surface needs gravity; constant/g is zero");
    bool water = false;
    for (const Material& m : materials.all())
      water = water || m.role() == Role::Water;
    if (!water) throw InputError(levelAt + "constant/materials has no water material");
  }
  for (const Filled& f : filled) {
    const RegionSpec& r = *f.spec;
    if (r.saturated == Saturation::Unset) continue;
    if (f.role != Role::Soil)
      throw InputError(saturatedAt(s, r) + "applies to a soil region; " + r.group + " is " +
                       (f.role == Role::Water ? "a water region" : "a wall"));
    const SoilWaterInteraction c = materials.interactionOf(f.material);
    if (r.saturated == Saturation::Yes && c.coupling != Coupling::Porous)
      throw InputError(saturatedAt(s, r) + "soil '" + r.material +
                       "' couples with the water by virtualProperties, which lets no water into "
                       "it; pore water needs a porous coupling (constant/materials, interactions "
                       "{ water-" +
                       r.material + " { type porous; porosity N; grainDiameter D; } })");
  }
  // Porous soil under water (open water above it in its column, or below waterLevel) must say
  // whether its pores start full: empty pores under water are not a state at rest.
  const std::vector<char> under = soilUnderWater<Dim>(p, materials, g, dp, s.origin.head<Dim>());
  std::vector<PoreRegion> pores;
  for (std::size_t r = 0; r < filled.size(); ++r)
    if (filled[r].spec->saturated == Saturation::Yes)
      pores.push_back({r, 0, 0, materials.interactionOf(filled[r].material).water});
  std::vector<std::size_t> poreOf; // the particles that get pore water
  std::vector<std::size_t> poreRegion;
  for (std::size_t i = 0; i < regionOf.size(); ++i) {
    const Filled& f = filled[regionOf[i]];
    const double z = p.position[i].dot(up);
    if (s.waterLevel && f.role == Role::Water && z > *s.waterLevel + 0.5 * dp * (1 + 1e-9))
      throw InputError(levelAt + "region " + f.spec->group + " has water at " +
                       at<Dim>(p.position[i]) + ", " + num(z - *s.waterLevel) +
                       " m above the still water's surface waterLevel " + num(*s.waterLevel) +
                       "; the water's pressure is hydrostatic from it, so no water may lie above");
    if (f.role != Role::Soil) continue;
    const bool porous = materials.interactionOf(f.material).coupling == Coupling::Porous;
    const bool wet = under[i] || (s.waterLevel && z < *s.waterLevel);
    if (porous && wet && f.spec->saturated == Saturation::Unset)
      throw InputError(s.where(*f.spec) + "soil '" + f.spec->material +
                       "' of a porous coupling (constant/materials interactions) starts under "
                       "water (at " +
                       at<Dim>(p.position[i]) +
                       ") with empty pores; give 'saturated yes;' (its pores full below "
                       "waterLevel) or 'saturated no;' (empty pores, the water enters them)");
    if (f.spec->saturated == Saturation::Yes && z < *s.waterLevel) {
      poreOf.push_back(i);
      poreRegion.push_back(regionOf[i]);
    }
  }
  // A pore water particle on each such lattice point, region by region.
  const std::size_t first = p.size();
  p.resize(first + poreOf.size());
  p.owned = p.size();
  std::size_t k = first;
  for (PoreRegion& r : pores) {
    r.begin = k;
    for (std::size_t q = 0; q < poreOf.size(); ++q) {
      if (poreRegion[q] != r.region) continue;
      const std::size_t i = poreOf[q];
      p.position[k] = p.position[i];
      p.velocity[k] = p.velocity[i];
      p.material[k] = r.water;
      p.role[k] = Role::Water;
      p.mass[k] = materials[r.water].referenceDensity() * std::pow(dp, Dim); // set by the state
      p.density[k] = materials[r.water].referenceDensity();
      p.id[k] = k;
      ++k;
    }
    r.end = k;
    if (r.end == r.begin)
      throw InputError(saturatedAt(s, *filled[r.region].spec) + "region " +
                       filled[r.region].spec->group +
                       " lies wholly above the still water's surface waterLevel " +
                       num(*s.waterLevel) + ": no pore to fill");
  }
  return pores;
}

} // namespace

std::vector<std::string> particleMaterialNames(const GenerateSettings& settings,
                                               const MaterialTable& materials) {
  std::vector<std::string> names = materials.names();
  for (const WallPatch& p : settings.patches)
    names.push_back("wall:" + p.name);
  return names;
}

template <int Dim>
Generation<Dim> generateParticles(const GenerateSettings& s, const GeometryMesh& mesh,
                                  const MaterialTable& materials, const Vec<Dim>& g,
                                  GenerationProgress* progress) {
  using VecD = Vec<Dim>;
  const double dp = s.dp;
  const std::string& file = mesh.file;

  // 1. The map between generateDict and the geometry, both ways.
  std::vector<Filled> filled;
  std::vector<std::pair<const RegionSpec*, const MeshGroup*>> layered;
  for (const RegionSpec& r : s.regions) {
    const MeshGroup* grp = mesh.find(r.group);
    if (!grp)
      throw InputError(s.where(r) + "no Physical group '" + r.group + "' in " + file +
                       "; its groups are: " + mesh.groupList());
    if (r.use == RegionUse::Ignore) continue;
    if (grp->dim == Dim) {
      if (grp->size() == 0)
        throw InputError(s.where(r) + "Physical group '" + r.group + "' of " + file +
                         " has no mesh elements");
      if (r.layers > 0)
        throw InputError(s.where(r) + "'layers' applies to boundary " + entityName(Dim - 1) +
                         "s; " + r.group + " is a " + entityName(Dim) +
                         " and is filled with wall particles as drawn");
      Filled f{&r, grp, 0, Role::Wall, 0};
      if (r.use == RegionUse::Material) {
        try {
          f.material = materials.index(r.material);
        } catch (const InputError& e) {
          throw InputError(s.where(r) + e.what() + " (constant/materials)");
        }
        f.role = materials[f.material].role();
        f.rho = materials[f.material].referenceDensity();
      } else {
        f.material = static_cast<std::uint16_t>(materials.size() + s.patchIndex(r.patch));
      }
      filled.push_back(f);
    } else if (grp->dim == Dim - 1) {
      if (r.use != RegionUse::Wall)
        throw InputError(s.where(r) + r.group + " is a " + entityName(grp->dim) +
                         ": only a wall can be laid along it (wall PATCH; layers N;), a material "
                         "fills a " +
                         entityName(Dim));
      layered.emplace_back(&r, grp);
    } else {
      throw InputError(s.where(r) + r.group + " is a " + entityName(grp->dim) + "; a " +
                       std::to_string(Dim) + "D case maps " + entityName(Dim) + "s and " +
                       entityName(Dim - 1) + "s");
    }
  }
  for (const MeshGroup& grp : mesh.groups)
    if (grp.dim >= Dim - 1 && !s.find(grp.name))
      throw InputError(s.file + ": Physical " + entityName(grp.dim) + " '" + grp.name + "' of " +
                       file + " maps to nothing; add it to regions (or write '" + grp.name +
                       " ignore;')");
  for (const std::string& e : mesh.unassigned)
    throw InputError(file + ": " + e +
                     " is in no Physical group, so nothing says what it is; "
                     "add it to one (mapped to ignore to leave it empty)");
  if (filled.empty()) throw InputError(s.file + ": no region to fill with particles");

  // The kernel support that walls must cover (Adami, Hu & Adams 2012; share/docs/sphGenerate.md,
  // "Wall layers").
  const double support = 2.0 * s.hFactor * dp;
  const int minLayers = static_cast<int>(std::ceil(support / dp - 1e-9));

  // 2. Fill the regions.
  std::vector<const MeshGroup*> groups;
  for (const Filled& f : filled)
    groups.push_back(f.group);
  // Bins the size of the boundary elements: the small ones there decide most points.
  const RegionClassifier<Dim> classifier(mesh.nodes, groups, std::max(dp, s.meshSize));
  const Lattice<Dim> lattice(s.lattice, dp, s.origin.head<Dim>());
  const Box<Dim> all = classifier.bounds();
  typename Lattice<Dim>::Index lo, hi;
  lattice.indexRange(all.min, all.max, lo, hi);
  std::int64_t rows = 1;
  for (int k = 1; k < Dim; ++k)
    rows *= std::max<std::int64_t>(0, hi[k] - lo[k] + 1);
  const std::int64_t ny = hi[1] - lo[1] + 1;

  struct Hit {
    VecD x;
    int region;
  };
  if (progress) progress->stage("filling");
  const int threads = omp_get_max_threads();
  std::vector<std::vector<Hit>> perThread(threads);
  int overlapA = -1, overlapB = -1;
  VecD overlapAt = VecD::Zero();
#pragma omp parallel
  {
    std::vector<Hit>& mine = perThread[omp_get_thread_num()];
    // Static schedule: thread t gets the t-th block of rows, so concatenating the threads'
    // hits in thread order gives the same particle order for any thread count.
    // Thread 0 holds the first block of rows: its share done is the fraction done.
    const bool reporter = progress && omp_get_thread_num() == 0;
    const double rowsOfReporter = std::max(1.0, std::ceil(double(rows) / omp_get_num_threads()));
    std::int64_t rowsDone = 0;
#pragma omp for schedule(static)
    for (std::int64_t row = 0; row < rows; ++row) {
      if (reporter) progress->fraction(double(rowsDone++) / rowsOfReporter);
      typename Lattice<Dim>::Index idx;
      idx[1] = lo[1] + row % std::max<std::int64_t>(1, ny);
      if constexpr (Dim == 3) idx[2] = lo[2] + row / ny;
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
        idx[0] = i;
        const VecD x = lattice.point(idx);
        int a = -1, b = -1;
        const int r =
            classifier.classify(x, latticeCoin(idx[0], idx[1], Dim == 3 ? idx[2] : 0), &a, &b);
        if (r >= 0) {
          mine.push_back({x, r});
        } else if (r == RegionClassifier<Dim>::overlap) {
#pragma omp critical(generateOverlap)
          if (overlapA < 0) {
            overlapA = a;
            overlapB = b;
            overlapAt = x;
          }
        }
      }
    }
  }
  if (overlapA >= 0)
    throw InputError(file + ": regions " + filled[overlapA].spec->group + " and " +
                     filled[overlapB].spec->group + " overlap (both hold the point " +
                     at<Dim>(overlapAt) + "); a point belongs to one region only");
  std::vector<std::size_t> regionCount(filled.size(), 0);
  std::size_t total = 0;
  for (const auto& v : perThread)
    for (const Hit& h : v)
      ++regionCount[h.region], ++total;
  for (std::size_t r = 0; r < filled.size(); ++r)
    if (regionCount[r] == 0)
      throw InputError(s.where(*filled[r].spec) + "region " + filled[r].spec->group +
                       " gets no particle at dp = " + num(dp) + " (its " + entityName(Dim) +
                       " measures " + num(filled[r].group->measure) +
                       "): dp is larger than the region; make dp smaller");

  auto inFluid = [&](const VecD& x) {
    for (std::size_t r = 0; r < filled.size(); ++r)
      if (filled[r].role != Role::Wall && classifier.contains(int(r), x)) return true;
    return false;
  };
  auto inAnyRegion = [&](const VecD& x) {
    for (std::size_t r = 0; r < filled.size(); ++r)
      if (classifier.contains(int(r), x)) return true;
    return false;
  };

  if (progress) progress->stage("walls");
  // Drawn walls must be as thick as the kernel support where they bound the fluid.
  for (std::size_t r = 0; r < filled.size(); ++r) {
    if (filled[r].role != Role::Wall) continue;
    for (const auto& [c, n] : boundaryFacets<Dim>(mesh.nodes, *filled[r].group)) {
      if (!inFluid(c + 0.25 * dp * n)) continue;
      double t = 0.25 * dp;
      while (t < support && classifier.contains(int(r), c - t * n))
        t += 0.25 * dp;
      if (t < support)
        throw InputError(
            s.where(*filled[r].spec) + "wall region " + filled[r].spec->group + " is only about " +
            num(t) + " m thick near " + at<Dim>(c) +
            " where it bounds the fluid; the kernel support 2h = 2 hFactor dp = " + num(support) +
            " m needs it at least that thick (" + std::to_string(minLayers) + " layers of dp)");
    }
  }

  // 3. Wall layers along boundary groups.
  std::vector<WallLayerInput<Dim>> wallInputs;
  std::vector<std::shared_ptr<const PrescribedMotion<Dim>>> motions; // by input; null: fixed
  for (const auto& [spec, grp] : layered) {
    const int N = spec->layers > 0 ? spec->layers : minLayers;
    if (N * dp < support - 1e-12 * dp)
      throw InputError(s.where(*spec) + "wall " + spec->group + ": layers " + std::to_string(N) +
                       " make " + num(N * dp) +
                       " m, less than the kernel support 2h = 2 hFactor dp = " + num(support) +
                       " m (hFactor " + num(s.hFactor) + "); use layers " +
                       std::to_string(minLayers) + " or more");
    wallInputs.push_back({grp, N});
    const std::string& motion = s.patches[s.patchIndex(spec->patch)].motion;
    motions.emplace_back();
    if (!motion.empty() && Dim == 2) // where it comes to rest (MovingWallRest.hpp), in 2D
      motions.back() =
          std::make_shared<const PrescribedMotion<Dim>>(PrescribedMotion<Dim>::fromDictionary(
              Dictionary::fromString(motion, s.where(*spec) + "motion"), s.caseRoot));
  }
  VecD centroid = VecD::Zero();
  double fluidMeasure = 0;
  for (const Filled& f : filled) {
    if (f.role == Role::Wall) continue;
    for (std::size_t q = 0; q < f.group->size(); ++q) {
      Vec3 c[4];
      Vec3 mid = Vec3::Zero();
      for (int k = 0; k <= Dim; ++k) {
        c[k] = mesh.nodes[f.group->simplices[q * (Dim + 1) + k]];
        mid += c[k] / double(Dim + 1);
      }
      const double m = simplexMeasure(c, Dim + 1);
      centroid += m * mid.head<Dim>();
      fluidMeasure += m;
    }
  }
  if (fluidMeasure > 0) centroid /= fluidMeasure;
  std::vector<WallPoint<Dim>> wallPoints;
  if (!wallInputs.empty()) {
    if (fluidMeasure <= 0)
      throw InputError(s.file + ": wall layers need a water or soil region to lay them around");
    wallPoints = boundaryWallLayers<Dim>(mesh.nodes, wallInputs, dp, lattice, inFluid, inAnyRegion,
                                         centroid, file);
  }
  if (progress) progress->stage("wall spacing");
  // Keep walls off the regions and off each other: nothing closer than dp/2.
  PointHash<Dim> regionHash(dp);
  if (!wallPoints.empty()) { // only the region particles near walls matter
    Box<Dim> near{wallPoints[0].position, wallPoints[0].position};
    for (const WallPoint<Dim>& w : wallPoints) {
      near.min = near.min.cwiseMin(w.position);
      near.max = near.max.cwiseMax(w.position);
    }
    for (const auto& v : perThread)
      for (const Hit& h : v)
        if ((h.x.array() >= near.min.array() - dp).all() &&
            (h.x.array() <= near.max.array() + dp).all())
          regionHash.insert(h.x);
  }
  // Nor where a moving wall comes to rest beside a fixed one (2D): the fixed wall's particles
  // there are dropped (generate/MovingWallRest.hpp).
  const std::vector<char> taken = takenByMovingWallsAtRest<Dim>(wallPoints, motions, dp);
  PointHash<Dim> wallHash(dp);
  std::vector<WallPoint<Dim>> walls;
  for (std::size_t k = 0; k < wallPoints.size(); ++k) {
    const WallPoint<Dim>& w = wallPoints[k];
    if (taken[k] || inAnyRegion(w.position) || regionHash.anyWithin(w.position, 0.5 * dp) ||
        wallHash.anyWithin(w.position, 0.5 * dp))
      continue;
    wallHash.insert(w.position);
    walls.push_back(w);
  }

  if (progress) progress->stage("initial state");
  // 4. The particle set.
  Generation<Dim> out;
  ParticleSet<Dim>& p = out.particles;
  p.materialNames = particleMaterialNames(s, materials);
  p.resize(total + walls.size());
  p.owned = p.size();
  double wallRho = materials[0].referenceDensity(); // dummy particles: the water's density
  for (const Material& m : materials.all())
    if (m.role() == Role::Water) {
      wallRho = m.referenceDensity();
      break;
    }
  const double cell = lattice.cellVolume(), layerCell = std::pow(dp, Dim);
  std::size_t i = 0;
  std::vector<int> regionOf(total);
  for (const auto& v : perThread)
    for (const Hit& h : v) {
      const Filled& f = filled[h.region];
      regionOf[i] = h.region;
      const double rho = f.role == Role::Wall ? wallRho : f.rho;
      p.position[i] = h.x;
      p.velocity[i] = f.spec->velocity.template head<Dim>();
      p.mass[i] = rho * cell;
      p.density[i] = rho;
      p.material[i] = f.material;
      p.role[i] = f.role;
      p.id[i] = i;
      ++i;
    }
  for (const WallPoint<Dim>& w : walls) {
    p.position[i] = w.position;
    p.mass[i] = wallRho * layerCell;
    p.density[i] = wallRho;
    p.material[i] =
        static_cast<std::uint16_t>(materials.size() + s.patchIndex(layered[w.input].first->patch));
    p.role[i] = Role::Wall;
    p.id[i] = i;
    ++i;
  }
  const std::vector<PoreRegion> pores = addPoreWater<Dim>(p, s, filled, regionOf, materials, g);
  setInitialState<Dim>(p, materials, g, dp, s.origin.head<Dim>(), s.waterLevel);
  if (!pores.empty()) setSuperficialDensity<Dim>(p, materials, s.kernel, s.hFactor * dp, cell);

  // The summary, in generateDict order.
  for (std::size_t r = 0; r < filled.size(); ++r) {
    const Filled& f = filled[r];
    RegionSummary line{f.spec->group,
                       p.materialNames[f.material],
                       f.role,
                       false,
                       regionCount[r],
                       0,
                       double(regionCount[r]) * cell,
                       f.group->measure};
    line.mass = double(regionCount[r]) * cell * (f.role == Role::Wall ? wallRho : f.rho);
    out.summary.push_back(line);
  }
  for (const PoreRegion& r : pores) {
    RegionSummary line{filled[r.region].spec->group + " pores",
                       materials[r.water].name,
                       Role::Water,
                       false,
                       0,
                       0,
                       0,
                       0};
    line.pores = true;
    for (std::size_t k = r.begin; k < r.end; ++k)
      line.mass += p.mass[k];
    line.count = r.end - r.begin;
    line.volume = double(line.count) * cell;
    out.summary.push_back(line);
  }
  for (std::size_t k = 0; k < layered.size(); ++k) {
    RegionSummary line{
        layered[k].first->group,   "wall:" + layered[k].first->patch, Role::Wall, true, 0, 0, 0,
        layered[k].second->measure};
    for (const WallPoint<Dim>& w : walls)
      if (w.input == int(k)) ++line.count;
    line.volume = double(line.count) * layerCell;
    line.mass = line.volume * wallRho;
    out.summary.push_back(line);
  }
  return out;
}

std::string summaryText(const std::vector<RegionSummary>& summary, int dim) {
  std::size_t water = 0, soil = 0, wall = 0;
  for (const RegionSummary& r : summary)
    (r.role == Role::Water ? water : r.role == Role::Soil ? soil : wall) += r.count;
  std::ostringstream s;
  s << water << " water, " << soil << " soil, " << wall << " boundary particles ("
    << water + soil + wall << " in all)\n";
  const char* vol = dim == 2 ? "area m^2" : "volume m^3";
  const char* mass = dim == 2 ? "mass kg/m" : "mass kg";
  char line[256];
  std::snprintf(line, sizeof line, "  %-16s %-14s %10s %14s %14s %14s %9s\n", "region", "as",
                "particles", mass, vol, "geometry", "error %");
  s << line;
  for (const RegionSummary& r : summary) {
    if (r.layered || r.pores) {
      std::snprintf(line, sizeof line, "  %-16s %-14s %10zu %14.6g %14.6g %14s %9s\n",
                    r.group.c_str(), r.what.c_str(), r.count, r.mass, r.volume,
                    r.pores ? "(pores)" : "(layers)", "-");
    } else {
      double err =
          r.geometryVolume > 0 ? 100.0 * (r.volume - r.geometryVolume) / r.geometryVolume : 0.0;
      if (std::abs(err) < 5e-4) err = 0; // no "-0.000"
      std::snprintf(line, sizeof line, "  %-16s %-14s %10zu %14.6g %14.6g %14.6g %9.3f\n",
                    r.group.c_str(), r.what.c_str(), r.count, r.mass, r.volume, r.geometryVolume,
                    err);
    }
    s << line;
  }
  return s.str();
}

std::string wallPatchesText(const GenerateSettings& settings) {
  std::ostringstream s;
  s << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
       "    object wallPatches;\n}\n"
       "// Written by sphGenerate from "
    << settings.file
    << ": one entry per wall patch; wall particles\n"
       "// carry the material \"wall:PATCH\" of the particle file.\n\n";
  for (const WallPatch& p : settings.patches) {
    s << p.name << "\n{\n    slip " << p.slip << ";\n    frictionAngle " << num(p.frictionAngle)
      << ";\n";
    if (!p.motion.empty()) s << "    motion\n    {\n" << p.motion << "    }\n";
    s << "}\n\n";
  }
  return s.str();
}

template Generation<2> generateParticles<2>(const GenerateSettings&, const GeometryMesh&,
                                            const MaterialTable&, const Vec<2>&,
                                            GenerationProgress*);
template Generation<3> generateParticles<3>(const GenerateSettings&, const GeometryMesh&,
                                            const MaterialTable&, const Vec<3>&,
                                            GenerationProgress*);

} // namespace sph
