#pragma once
// How an error crosses Cap'n Proto, and how a stub turns what arrives back into C++ errors.
//
// An ApiError travels as a FAILED kj::Exception whose description is
//
//     meshswap.ApiError(<code>): <message>
//
// (the fixed prefix, the decimal code, "): ", then the message verbatim). A stub looks for the
// prefix anywhere in the description: capnp's RPC layer prepends "remote exception: " to a
// description that crossed a connection.
#include <optional>
#include <string>
#include <string_view>

#include <kj/exception.h>

namespace meshswap::glue {

inline constexpr std::string_view kApiErrorPrefix = "meshswap.ApiError(";

struct WireApiError {
  int code;
  std::string message;
};

/// The kj::Exception that carries (code, message) to the caller's stub.
kj::Exception encode_api_error(int code, std::string_view message);

/// (code, message) if the description carries an encoded ApiError.
std::optional<WireApiError> decode_api_error(std::string_view description);

/// Throws what a stub's caller sees for a kj::Exception from `call` ("Interface.method"):
/// PeerGone when disconnected, the encoded ApiError, else ApiError(failure, description).
/// Every message starts with "<call>: ".
[[noreturn]] void throw_as_api_error(std::string_view call, const kj::Exception& exception);

}  // namespace meshswap::glue
