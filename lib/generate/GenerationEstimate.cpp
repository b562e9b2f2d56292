#include "generate/GenerationEstimate.hpp"

#include "core/Error.hpp"
#include "core/MemoryBudget.hpp"
#include "generate/Lattice.hpp"

#include <cmath>
#include <cstdio>

namespace sph {

namespace {

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

} // namespace

double generateBytesPerParticle(int dim) {
  return dim == 2 ? 300 : 350;
}

GenerationEstimate estimateGeneration(const GenerateSettings& s, const GeometryMesh& survey,
                                      int dim) {
  GenerationEstimate e;
  const double cell = dim == 2 ? Lattice<2>(s.lattice, s.dp, Vec<2>::Zero()).cellVolume()
                               : Lattice<3>(s.lattice, s.dp, Vec<3>::Zero()).cellVolume();
  const int defaultLayers = static_cast<int>(std::ceil(2.0 * s.hFactor - 1e-9));
  const char* unit = dim == 2 ? " m^2" : " m^3";
  for (const RegionSpec& r : s.regions) {
    const MeshGroup* g = survey.find(r.group);
    if (!g || r.use == RegionUse::Ignore) continue;
    if (!e.parts.empty()) e.parts += ", ";
    if (g->dim == dim) {
      e.particles += g->measure / cell;
      e.parts += r.group + " " + number(g->measure) + unit;
    } else if (g->dim == dim - 1) {
      const int layers = r.layers > 0 ? r.layers : defaultLayers;
      e.particles += layers * g->measure / std::pow(s.dp, dim - 1);
      e.parts += r.group + " " + std::to_string(layers) + " layers along " + number(g->measure) +
                 (dim == 2 ? " m" : " m^2");
    }
  }
  e.bytes = e.particles * generateBytesPerParticle(dim);
  return e;
}

std::string estimateText(const GenerationEstimate& e) {
  return "about " + number(e.particles) + " particles (" + e.parts + "), " + bytesText(e.bytes);
}

void requireGenerationFits(const GenerationEstimate& e, const GenerateSettings& s,
                           double available) {
  const std::string refusal =
      memoryRefusal("dp = " + number(s.dp) + " m makes about " + number(e.particles) +
                        " particles (" + e.parts + "), which",
                    e.bytes, available, "make dp larger");
  if (!refusal.empty())
    throw InputError(s.file + ":" + std::to_string(s.dpLine) + ": key 'dp' in " + s.file + ": " +
                     refusal);
}

} // namespace sph
