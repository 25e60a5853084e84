#pragma once
// collectively: one step that any rank may fail, ended together. Every rank runs `step`
// (which makes no collective call that a failing rank could miss); then the ranks agree: if
// any failed, the lowest failing rank says why (meshswap's message: the file or call and the
// reason) and every rank returns its exit code; else kOk.
#include <mpi.h>

#include <exception>
#include <string_view>

#include "commands.hpp"
#include "failure.hpp"
#include "mpi_comm.hpp"

namespace meshswap::mpi {

template <typename Step>
int collectively(MPI_Comm comm, std::string_view program, Step&& step) {
  std::exception_ptr failure;
  try {
    step();
  } catch (...) {
    failure = std::current_exception();
  }
  const int ranks = size_of(comm), me = rank_of(comm);
  const std::int32_t first = all_reduce<std::int32_t>(failure ? me : ranks, MPI_MIN, comm);
  if (first == ranks) return cli::kOk;
  std::int32_t code = cli::kInternalError;
  if (me == first) {
    try {
      std::rethrow_exception(failure);
    } catch (...) {
      code = cli::exit_code_of_failure(program);
    }
  }
  check(MPI_Bcast(&code, 1, MPI_INT32_T, first, comm), "MPI_Bcast");
  return code;
}

}  // namespace meshswap::mpi
