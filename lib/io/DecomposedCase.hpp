#pragma once
// A decomposed case, OpenFOAM's layout: one folder per subdomain, each a case of its own times.
//
//   damBreak2D/processor0/0/particles   damBreak2D/processor1/0/particles   ...
//
// sphDecompose writes it, sphReconstruct merges it back, sphToVTK converts it per processor.
#include "io/CaseDirectory.hpp"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace sph {

/// "processor3".
std::string processorName(int subdomain);

struct DecomposedCase {
  std::vector<std::filesystem::path> processors; // processor0 ... processorN-1, in order
  /// The times that every processor holds (with particles), sorted; `path` is processor0's.
  std::vector<TimeDirectory> times;
  /// Time folders that only some processors hold (a parallel run stopped while writing).
  std::vector<std::string> incompleteTimes;

  bool empty() const { return processors.empty(); }
  std::filesystem::path particles(std::size_t processor, const TimeDirectory& t) const {
    return processors[processor] / t.name / "particles";
  }
};

/// The processor folders of a case (none: an empty DecomposedCase). Throws InputError when
/// their numbers have a gap ("processor1 is missing beside processor0 and processor2").
DecomposedCase decomposedCase(const CaseDirectory& caseDir);

/// decomposedCase() for a tool that reads the processor files: prints to `out` one warning
/// line for each time only some processors hold; throws InputError when the case has no
/// processor folder or no time that all of them hold.
DecomposedCase readableDecomposedCase(const CaseDirectory& caseDir, std::ostream& out);

/// Every folder named processor<number> of the case, by number, gaps or not.
std::vector<std::filesystem::path> processorDirectories(const CaseDirectory& caseDir);

} // namespace sph
