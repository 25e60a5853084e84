#pragma once
// The two errors a call through the generated glue can raise.
//
//  - ApiError: the implementation refused the call (a caller's mistake or a failure on its
//    side). Carries an iBase error code; crosses every glue layer with code and message intact.
//  - PeerGone: the other side of the connection disconnected or died; the call may or may not
//    have run. Not an ApiError, since no implementation answered.
#include <stdexcept>
#include <string>

namespace meshswap::glue {

/// iBase 1.4's iBase_ErrorType (idl/mesh.capnp ErrorType): the codes the IDL's
/// implementations raise, and the only error codes of the project.
enum class ErrorCode : int {
  success = 0,
  mesh_already_loaded = 1,
  file_not_found = 2,
  file_write_error = 3,
  nil_array = 4,
  bad_array_size = 5,
  bad_array_dimension = 6,
  invalid_entity_handle = 7,
  invalid_entity_count = 8,
  invalid_entity_type = 9,
  invalid_entity_topology = 10,
  bad_type_and_topo = 11,
  entity_creation_error = 12,
  invalid_tag_handle = 13,
  tag_not_found = 14,
  tag_already_exists = 15,
  tag_in_use = 16,
  invalid_entityset_handle = 17,
  invalid_iterator_handle = 18,
  invalid_argument = 19,
  memory_allocation_failed = 20,
  not_supported = 21,
  failure = 22,
};

class ApiError : public std::runtime_error {
 public:
  ApiError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ApiError(ErrorCode code, const std::string& message)
      : ApiError(static_cast<int>(code), message) {}

  /// An iBase error code; any int an implementation chose is carried unchanged.
  int code() const noexcept { return code_; }

 private:
  int code_;
};

class PeerGone : public std::runtime_error {
 public:
  explicit PeerGone(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace meshswap::glue
