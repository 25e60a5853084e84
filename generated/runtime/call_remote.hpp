#pragma once
// How a stub runs one call: everything that fails inside becomes ApiError or PeerGone, and
// every message names the call ("Interface.method: ...").
#include <string>
#include <string_view>

#include <kj/exception.h>

#include "runtime/api_error.hpp"
#include "runtime/wire_error.hpp"

namespace meshswap::glue {

template <class Body>
auto call_remote(std::string_view call, Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const kj::Exception& exception) {
    throw_as_api_error(call, exception);
  } catch (const ApiError& error) {  // raised on this side, before or after the wire
    throw ApiError(error.code(), std::string(call) + ": " + error.what());
  }
}

}  // namespace meshswap::glue
