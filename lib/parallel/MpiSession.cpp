#include "parallel/MpiSession.hpp"

#include "core/Error.hpp"

#include <mpi.h>

namespace sph {

MpiSession::MpiSession(int& argc, char**& argv) {
  int running = 0;
  MPI_Initialized(&running);
  if (!running) {
    if (MPI_Init(&argc, &argv) != MPI_SUCCESS) throw RunError("MPI_Init failed");
    started_ = true;
  }
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
}

MpiSession::~MpiSession() {
  if (started_) MPI_Finalize();
}

void MpiSession::requireOneRank(const std::string& tool) const {
  if (ranks_ != 1)
    throw InputError(tool + " runs on one rank, not " + std::to_string(ranks_) +
                     ": start it without mpirun (it writes every processor folder itself)");
}

} // namespace sph
