#include "db/error.hpp"

namespace meshswap::db {

const char* error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::success: return "SUCCESS";
    case ErrorCode::mesh_already_loaded: return "MESH_ALREADY_LOADED";
    case ErrorCode::file_not_found: return "FILE_NOT_FOUND";
    case ErrorCode::file_write_error: return "FILE_WRITE_ERROR";
    case ErrorCode::nil_array: return "NIL_ARRAY";
    case ErrorCode::bad_array_size: return "BAD_ARRAY_SIZE";
    case ErrorCode::bad_array_dimension: return "BAD_ARRAY_DIMENSION";
    case ErrorCode::invalid_entity_handle: return "INVALID_ENTITY_HANDLE";
    case ErrorCode::invalid_entity_count: return "INVALID_ENTITY_COUNT";
    case ErrorCode::invalid_entity_type: return "INVALID_ENTITY_TYPE";
    case ErrorCode::invalid_entity_topology: return "INVALID_ENTITY_TOPOLOGY";
    case ErrorCode::bad_type_and_topo: return "BAD_TYPE_AND_TOPO";
    case ErrorCode::entity_creation_error: return "ENTITY_CREATION_ERROR";
    case ErrorCode::invalid_tag_handle: return "INVALID_TAG_HANDLE";
    case ErrorCode::tag_not_found: return "TAG_NOT_FOUND";
    case ErrorCode::tag_already_exists: return "TAG_ALREADY_EXISTS";
    case ErrorCode::tag_in_use: return "TAG_IN_USE";
    case ErrorCode::invalid_entityset_handle: return "INVALID_ENTITYSET_HANDLE";
    case ErrorCode::invalid_iterator_handle: return "INVALID_ITERATOR_HANDLE";
    case ErrorCode::invalid_argument: return "INVALID_ARGUMENT";
    case ErrorCode::memory_allocation_failed: return "MEMORY_ALLOCATION_FAILED";
    case ErrorCode::not_supported: return "NOT_SUPPORTED";
    case ErrorCode::failure: return "FAILURE";
  }
  return "UNKNOWN";
}

}  // namespace meshswap::db
