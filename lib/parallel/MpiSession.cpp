#include "parallel/MpiSession.hpp"

#include "core/Error.hpp"

#include <cstdlib>
#include <mpi.h>

namespace sph {

MpiSession::MpiSession(int& argc, char**& argv) {
  int running = 0;
  MPI_Initialized(&running);
  if (!running) {
    // MPI is called outside the OpenMP regions only, by the thread that started it.
    int provided = 0;
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
      throw RunError("MPI_Init_thread failed");
    started_ = true;
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      started_ = false;
      throw RunError("this MPI does not support threads (MPI_THREAD_FUNNELED)");
    }
  }
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
}

MpiSession::~MpiSession() {
  if (started_) MPI_Finalize();
}

int launcherRanks() {
  // OpenMPI's, then MPICH's (and srun's PMI).
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) {
      const int n = std::atoi(v);
      if (n > 0) return n;
    }
  return 1;
}

void MpiSession::requireOneRank(const std::string& tool) const {
  if (ranks_ != 1)
    throw InputError(tool + " runs on one rank, not " + std::to_string(ranks_) +
                     ": start it without mpirun (it writes every processor folder itself)");
}

} // namespace sph
