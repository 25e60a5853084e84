#pragma once
// Errors a caller of the database can cause. The codes are iBase's, so that they cross the
// IDL unchanged; the message names the call and the reason.
#include <stdexcept>
#include <string>

namespace meshswap::db {

enum class ErrorCode : int {
  success = 0,
  file_not_found = 3,
  file_write_error = 4,
  bad_array_size = 7,
  invalid_entity_handle = 9,
  invalid_entity_count = 10,
  invalid_entity_type = 11,
  invalid_entity_topology = 12,
  entity_creation_error = 14,
  invalid_tag_handle = 15,
  tag_not_found = 16,
  tag_already_exists = 17,
  tag_in_use = 18,
  invalid_entityset_handle = 19,
  invalid_iterator_handle = 20,
  invalid_argument = 21,
  not_supported = 23,
  failure = 24,
};

const char* error_code_name(ErrorCode code);

class DbError : public std::runtime_error {
 public:
  DbError(ErrorCode code, const std::string& call, const std::string& reason)
      : std::runtime_error(call + ": " + reason), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace meshswap::db
