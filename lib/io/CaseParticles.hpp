#pragma once
// Where the particles of a case's written times are: its own time folders, or the processor
// folders of a case run with -parallel (DecomposedCase.hpp), read as one set merged by id
// (SubdomainMerge.hpp), the particles sphReconstruct would write. sphProbe and sphToVTK take
// their times from here.
#include "core/ParticleSet.hpp"
#include "io/CaseDirectory.hpp"
#include "io/DecomposedCase.hpp"
#include "io/ParticleFile.hpp"

#include <filesystem>
#include <optional>
#include <ostream>
#include <vector>

namespace sph {

struct CaseParticles {
  std::optional<DecomposedCase> decomposed; // none: the case's own time folders
  std::vector<TimeDirectory> times;         // sorted

  /// The particle files of time t: one, or one per processor.
  std::vector<std::filesystem::path> files(const TimeDirectory& t) const;
  /// The dimension in the header of t's first file.
  int dimension(const TimeDirectory& t) const;
  /// The particles of time t, merged when decomposed (sorted by id, as sphReconstruct writes
  /// them); info, when given, receives the time and step (and, undecomposed, the header).
  template <int Dim>
  ParticleSet<Dim> read(const TimeDirectory& t, ParticleFileInfo* info = nullptr) const;
  /// The time among `times` equal to t (CaseDirectory's sameTime), or none.
  std::optional<TimeDirectory> find(double t) const;
};

/// The processor folders when `decomposedAsked` (-decomposed), or when the case has no time
/// folder of its own but processor folders (a line saying so printed to log); otherwise the
/// case's time folders. Throws InputError as readableDecomposedCase does.
CaseParticles caseParticles(const CaseDirectory& caseDir, bool decomposedAsked, std::ostream& log);

extern template ParticleSet<2> CaseParticles::read<2>(const TimeDirectory&,
                                                      ParticleFileInfo*) const;
extern template ParticleSet<3> CaseParticles::read<3>(const TimeDirectory&,
                                                      ParticleFileInfo*) const;

} // namespace sph
