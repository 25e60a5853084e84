#include "api/cavity_lists.hpp"

#include <string>

#include "db/error.hpp"

namespace meshswap::api {

using db::DbError;
using db::ErrorCode;

namespace {

void check_offsets(std::span<const std::int32_t> offsets, std::size_t cavities, std::size_t total, const char* what,
                   const char* call) {
  if (offsets.size() != cavities + 1) {
    throw DbError(ErrorCode::bad_array_size, call, std::string(what) + " needs one entry more than newBoundaries");
  }
  if (offsets[0] != 0 || static_cast<std::size_t>(offsets[cavities]) != total) {
    throw DbError(ErrorCode::bad_array_size, call, std::string(what) + " must run from 0 to the number of entries");
  }
  for (std::size_t k = 0; k < cavities; ++k) {
    if (offsets[k + 1] <= offsets[k]) {
      throw DbError(ErrorCode::bad_array_size, call, std::string(what) + " gives cavity " + std::to_string(k) + " no entry");
    }
  }
}

}  // namespace

std::size_t check_cavity_lists(const CavityLists& in, std::size_t per, const char* call) {
  const std::size_t cavities = in.newBoundaries.size();
  if (in.oldMade.size() != in.oldCells.size()) {
    throw DbError(ErrorCode::bad_array_size, call, "oldMade and oldCells differ in length");
  }
  if (in.newVertices.size() % per != 0) {
    throw DbError(ErrorCode::bad_array_size, call, "newVertices is not a multiple of " + std::to_string(per));
  }
  check_offsets(in.oldOffsets, cavities, in.oldCells.size(), "oldOffsets", call);
  check_offsets(in.newOffsets, cavities, in.newVertices.size() / per, "newOffsets", call);
  return cavities;
}

}  // namespace meshswap::api
