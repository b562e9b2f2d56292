#pragma once
// MPI for a tool that needs it: sphDecompose (Zoltan, one rank) and `sphSolve -parallel`;
// started on construction (threads funnelled: MPI outside the OpenMP regions), finalised on
// destruction. The serial tools never create one, so they never start MPI.
#include <string>

namespace sph {

class MpiSession {
public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int ranks() const { return ranks_; }
  /// InputError when the tool was started on more than one rank (`mpirun -np 2 sphDecompose`):
  /// every rank would write the same processor folders.
  void requireOneRank(const std::string& tool) const;

private:
  int ranks_ = 1;
  bool started_ = false; // false when MPI was already running (a test's main started it)
};

/// The ranks a launcher (mpirun, srun) started this program on, read from its environment
/// without starting MPI; 1 when none did.
int launcherRanks();

} // namespace sph
