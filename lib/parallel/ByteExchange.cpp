#include "parallel/ByteExchange.hpp"

#include "core/Error.hpp"
#include "parallel/RankReductions.hpp"

#include <algorithm>
#include <climits>
#include <mpi.h>
#include <string>

namespace sph {

ByteExchange::ByteExchange() {
  const auto n = static_cast<std::size_t>(worldRanks());
  sendBytes_.assign(n, 0);
  sendAt_.assign(n, 0);
  recvBytes_.assign(n, 0);
  recvAt_.assign(n, 0);
}

void ByteExchange::clear() {
  send.clear();
  std::fill(sendBytes_.begin(), sendBytes_.end(), 0);
  marked_ = 0;
}

void ByteExchange::endDestination(int r) {
  const std::size_t bytes = send.size() - marked_;
  if (send.size() > INT_MAX)
    throw RunError("a rank's exchange exceeds 2 GiB (" + std::to_string(send.size()) +
                   " bytes): use more ranks");
  sendBytes_[static_cast<std::size_t>(r)] = static_cast<int>(bytes);
  marked_ = send.size();
}

void ByteExchange::exchange() {
  MPI_Alltoall(sendBytes_.data(), 1, MPI_INT, recvBytes_.data(), 1, MPI_INT, MPI_COMM_WORLD);
  long total = 0;
  for (std::size_t r = 0; r < sendBytes_.size(); ++r) {
    sendAt_[r] = r == 0 ? 0 : sendAt_[r - 1] + sendBytes_[r - 1];
    recvAt_[r] = static_cast<int>(total);
    total += recvBytes_[r];
  }
  if (total > INT_MAX)
    throw RunError("a rank receives more than 2 GiB in one exchange: use more ranks");
  recv.resize(static_cast<std::size_t>(total));
  MPI_Alltoallv(send.data(), sendBytes_.data(), sendAt_.data(), MPI_BYTE, recv.data(),
                recvBytes_.data(), recvAt_.data(), MPI_BYTE, MPI_COMM_WORLD);
  marked_ = 0;
}

} // namespace sph
