#pragma once
// One all-to-all exchange of packed particle data between the ranks of MPI_COMM_WORLD: the
// caller packs each destination's bytes in rank order (FieldPacking.hpp) and reads each
// source's bytes in rank order. The buffers are kept between exchanges, so that a step
// allocates nothing once they have grown to their size.
#include <cstddef>
#include <vector>

namespace sph {

class ByteExchange {
public:
  ByteExchange();

  int ranks() const { return static_cast<int>(sendBytes_.size()); }
  /// Empties the send buffer for a new exchange.
  void clear();
  /// Marks the bytes appended to `send` since the last mark as destination rank r's (call in
  /// rank order).
  void endDestination(int r);
  /// The exchange (collective): afterwards recv holds every source's bytes in rank order.
  void exchange();
  /// clear, pack(r) appending destination r's bytes to `send` for each rank in order, exchange.
  template <class Pack>
  void exchange(Pack&& pack) {
    clear();
    for (int r = 0; r < ranks(); ++r) {
      pack(r);
      endDestination(r);
    }
    exchange();
  }
  std::size_t receivedFrom(int r) const { return static_cast<std::size_t>(recvBytes_[r]); }

  std::vector<char> send, recv;

private:
  std::vector<int> sendBytes_, sendAt_, recvBytes_, recvAt_;
  std::size_t marked_ = 0;
};

} // namespace sph
