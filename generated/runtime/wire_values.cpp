#include "runtime/wire_values.hpp"

#include <string>

#include "runtime/api_error.hpp"

namespace meshswap::glue {

unsigned wire_size(std::size_t size) {
  if (size > kMaxListSize) {
    throw ApiError(ErrorCode::bad_array_size,
                   "an array of " + std::to_string(size) +
                       " elements exceeds Cap'n Proto's limit of " +
                       std::to_string(kMaxListSize));
  }
  return static_cast<unsigned>(size);
}

}  // namespace meshswap::glue
