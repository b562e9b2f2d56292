// The tests of lib/parallel run with MPI started (Zoltan needs it), one rank; unitTests
// never starts MPI.
#include "parallel/MpiSession.hpp"

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  sph::MpiSession mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
