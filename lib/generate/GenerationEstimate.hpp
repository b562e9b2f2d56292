#pragma once
// How many particles a generateDict makes, and the memory sphGenerate needs for them, from
// the regions' areas (volumes) and the walls' lengths (areas) before any lattice point is
// tried: dp 1e-7 for 1e-2 is refused in a second, with the figure, instead of running for
// hours (share/docs/sphGenerate.md, "Size of a generation").
#include "generate/GenerateSettings.hpp"
#include "generate/GeometryMesh.hpp"

#include <string>

namespace sph {

struct GenerationEstimate {
  double particles = 0; // region lattice points plus wall layer particles
  double bytes = 0;     // sphGenerate's peak memory for them
  std::string parts;    // "water 0.12 m^2, tank 3 layers along 2.4 m"
};

/// Peak bytes per particle of sphGenerate: the particle set, the lattice hits of the fill
/// and the particle file's text (measured: share/docs/sphGenerate.md, "Performance").
double generateBytesPerParticle(int dim);

/// The estimate for `settings` on the groups' measures of `survey`; groups the survey lacks
/// count nothing (generateParticles reports them).
GenerationEstimate estimateGeneration(const GenerateSettings& settings, const GeometryMesh& survey,
                                      int dim);

/// "about 1.2e+13 particles (water 0.12 m^2, ...), 3.1e+03 TB"
std::string estimateText(const GenerationEstimate& e);

/// Throws InputError at generateDict's dp unless the estimate fits `available` bytes.
void requireGenerationFits(const GenerationEstimate& e, const GenerateSettings& settings,
                           double available);

} // namespace sph
