#pragma once
// Typed wrappers over the few MPI calls meshswap-mpi makes. Every rank of the communicator
// calls each collective in the same order; a failed call throws MpiError naming it.
#include <mpi.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace meshswap::mpi {

class MpiError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline void check(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw MpiError(std::string(call) + " failed: " + std::string(text, static_cast<std::size_t>(length)));
}

inline int rank_of(MPI_Comm comm) {
  int r = 0;
  check(MPI_Comm_rank(comm, &r), "MPI_Comm_rank");
  return r;
}
inline int size_of(MPI_Comm comm) {
  int n = 0;
  check(MPI_Comm_size(comm, &n), "MPI_Comm_size");
  return n;
}

template <typename T>
MPI_Datatype datatype_of() {
  if constexpr (std::is_same_v<T, double>) return MPI_DOUBLE;
  else if constexpr (std::is_same_v<T, float>) return MPI_FLOAT;
  else if constexpr (std::is_same_v<T, std::int32_t>) return MPI_INT32_T;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return MPI_UINT8_T;
  else if constexpr (std::is_same_v<T, std::uint32_t>) return MPI_UINT32_T;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return MPI_UINT64_T;
  else static_assert(sizeof(T) == 0, "no MPI datatype for this type");
}

/// The elements of `values` reduced by `op` over every rank, in place on every rank (each
/// rank's vector as long as the others').
template <typename T>
void all_reduce(std::vector<T>& values, MPI_Op op, MPI_Comm comm) {
  constexpr std::size_t kChunk = std::size_t{1} << 28;  // MPI counts are ints
  for (std::size_t at = 0; at < values.size(); at += kChunk) {
    const int n = static_cast<int>(std::min(kChunk, values.size() - at));
    check(MPI_Allreduce(MPI_IN_PLACE, values.data() + at, n, datatype_of<T>(), op, comm), "MPI_Allreduce");
  }
}

template <typename T>
T all_reduce(T value, MPI_Op op, MPI_Comm comm) {
  check(MPI_Allreduce(MPI_IN_PLACE, &value, 1, datatype_of<T>(), op, comm), "MPI_Allreduce");
  return value;
}

/// Raw bytes from `root` to every rank, in chunks an int counts.
inline void broadcast_bytes(void* data, std::size_t bytes, int root, MPI_Comm comm) {
  constexpr std::size_t kChunk = std::size_t{1} << 30;
  auto* p = static_cast<char*>(data);
  for (std::size_t at = 0; at < bytes; at += kChunk) {
    check(MPI_Bcast(p + at, static_cast<int>(std::min(kChunk, bytes - at)), MPI_BYTE, root, comm), "MPI_Bcast");
  }
}

/// Root's vector on every rank (any trivially copyable element).
template <typename T>
void broadcast(std::vector<T>& values, int root, MPI_Comm comm) {
  static_assert(std::is_trivially_copyable_v<T>);
  std::uint64_t n = values.size();
  broadcast_bytes(&n, sizeof n, root, comm);
  values.resize(n);
  broadcast_bytes(values.data(), n * sizeof(T), root, comm);
}

/// Raw bytes to one rank and from one, in chunks an int counts (the receiver knows how many).
inline void send_bytes(const void* data, std::size_t bytes, int to, MPI_Comm comm) {
  constexpr std::size_t kChunk = std::size_t{1} << 30;
  const auto* p = static_cast<const char*>(data);
  for (std::size_t at = 0; at < bytes; at += kChunk) {
    check(MPI_Send(p + at, static_cast<int>(std::min(kChunk, bytes - at)), MPI_BYTE, to, 0, comm), "MPI_Send");
  }
}
inline void receive_bytes(void* data, std::size_t bytes, int from, MPI_Comm comm) {
  constexpr std::size_t kChunk = std::size_t{1} << 30;
  auto* p = static_cast<char*>(data);
  for (std::size_t at = 0; at < bytes; at += kChunk) {
    check(MPI_Recv(p + at, static_cast<int>(std::min(kChunk, bytes - at)), MPI_BYTE, from, 0, comm,
                   MPI_STATUS_IGNORE),
          "MPI_Recv");
  }
}

/// Every rank's vector, in rank order, on `root` (empty elsewhere).
template <typename T>
std::vector<T> gather_to(const std::vector<T>& mine, int root, MPI_Comm comm) {
  static_assert(std::is_trivially_copyable_v<T>);
  const int me = rank_of(comm), ranks = size_of(comm);
  std::uint64_t n = mine.size();
  std::vector<std::uint64_t> counts(me == root ? static_cast<std::size_t>(ranks) : 0);
  check(MPI_Gather(&n, 1, MPI_UINT64_T, counts.data(), 1, MPI_UINT64_T, root, comm), "MPI_Gather");
  if (me != root) {
    send_bytes(mine.data(), mine.size() * sizeof(T), root, comm);
    return {};
  }
  std::uint64_t total = 0;
  for (std::uint64_t c : counts) total += c;
  std::vector<T> all(total);
  std::size_t at = 0;
  for (int r = 0; r < ranks; ++r) {
    const std::size_t count = counts[static_cast<std::size_t>(r)];
    if (r == root) {
      std::copy(mine.begin(), mine.end(), all.begin() + static_cast<std::ptrdiff_t>(at));
    } else {
      receive_bytes(all.data() + at, count * sizeof(T), r, comm);
    }
    at += count;
  }
  return all;
}

/// Every rank's vector, in rank order, on every rank.
template <typename T>
std::vector<T> gather_everywhere(const std::vector<T>& mine, MPI_Comm comm) {
  std::vector<T> all = gather_to(mine, 0, comm);
  broadcast(all, 0, comm);
  return all;
}

/// The sum of `value` over the ranks below this one (0 on rank 0).
inline std::uint64_t sum_below(std::uint64_t value, MPI_Comm comm) {
  std::uint64_t below = 0;
  check(MPI_Exscan(&value, &below, 1, MPI_UINT64_T, MPI_SUM, comm), "MPI_Exscan");
  return rank_of(comm) == 0 ? 0 : below;
}

/// outgoing[r] to rank r, for every r; returns what every rank sent this one, in rank order.
/// Each rank's share must be under 2 GiB (MPI counts bytes in ints).
template <typename T>
std::vector<T> exchange(const std::vector<std::vector<T>>& outgoing, MPI_Comm comm) {
  static_assert(std::is_trivially_copyable_v<T>);
  const auto ranks = static_cast<std::size_t>(size_of(comm));
  std::vector<int> send_counts(ranks), send_at(ranks), receive_counts(ranks), receive_at(ranks);
  std::vector<char> sent;
  for (std::size_t r = 0; r < ranks; ++r) {
    const std::size_t bytes = outgoing[r].size() * sizeof(T);
    if (bytes > static_cast<std::size_t>(INT32_MAX) || sent.size() + bytes > static_cast<std::size_t>(INT32_MAX))
      throw MpiError("exchange: more than 2 GiB for one rank");
    send_at[r] = static_cast<int>(sent.size());
    send_counts[r] = static_cast<int>(bytes);
    const auto* p = reinterpret_cast<const char*>(outgoing[r].data());
    sent.insert(sent.end(), p, p + bytes);
  }
  check(MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT, comm), "MPI_Alltoall");
  std::size_t total = 0;
  for (std::size_t r = 0; r < ranks; ++r) {
    receive_at[r] = static_cast<int>(total);
    total += static_cast<std::size_t>(receive_counts[r]);
    if (total > static_cast<std::size_t>(INT32_MAX)) throw MpiError("exchange: more than 2 GiB to one rank");
  }
  std::vector<T> received(total / sizeof(T));
  check(MPI_Alltoallv(sent.data(), send_counts.data(), send_at.data(), MPI_BYTE, received.data(), receive_counts.data(),
                      receive_at.data(), MPI_BYTE, comm),
        "MPI_Alltoallv");
  return received;
}

}  // namespace meshswap::mpi
