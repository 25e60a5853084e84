#pragma once
// Errors a caller of the database can cause. The codes are iBase's (the glue's ErrorCode), so
// that they cross the IDL unchanged; the message names the call and the reason.
#include <string>

#include "runtime/api_error.hpp"

namespace meshswap::db {

using glue::ErrorCode;

const char* error_code_name(ErrorCode code);

/// An ApiError, so that it crosses every glue layer with its code.
class DbError : public glue::ApiError {
 public:
  DbError(ErrorCode code, const std::string& call, const std::string& reason)
      : glue::ApiError(code, call + ": " + reason) {}
  ErrorCode code() const { return static_cast<ErrorCode>(glue::ApiError::code()); }
};

}  // namespace meshswap::db
