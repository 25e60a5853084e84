#include "runtime/wire_error.hpp"

#include <charconv>

#include "runtime/api_error.hpp"

namespace meshswap::glue {
namespace {

constexpr std::string_view kCodeEnd = "): ";

kj::ArrayPtr<const char> chars(std::string_view text) { return {text.data(), text.size()}; }

std::string prefixed(std::string_view call, std::string_view message) {
  std::string text(call);
  text += ": ";
  text += message;
  return text;
}

}  // namespace

kj::Exception encode_api_error(int code, std::string_view message) {
  return kj::Exception(kj::Exception::Type::FAILED, __FILE__, __LINE__,
                       kj::str(chars(kApiErrorPrefix), code, chars(kCodeEnd), chars(message)));
}

std::optional<WireApiError> decode_api_error(std::string_view description) {
  const std::size_t start = description.find(kApiErrorPrefix);
  if (start == std::string_view::npos) return std::nullopt;
  const std::string_view rest = description.substr(start + kApiErrorPrefix.size());
  int code = 0;
  const auto [end, status] = std::from_chars(rest.data(), rest.data() + rest.size(), code);
  if (status != std::errc{}) return std::nullopt;
  const std::string_view after_code = rest.substr(static_cast<std::size_t>(end - rest.data()));
  if (!after_code.starts_with(kCodeEnd)) return std::nullopt;
  return WireApiError{code, std::string(after_code.substr(kCodeEnd.size()))};
}

void throw_as_api_error(std::string_view call, const kj::Exception& exception) {
  const std::string_view description(exception.getDescription().cStr(),
                                     exception.getDescription().size());
  if (exception.getType() == kj::Exception::Type::DISCONNECTED) {
    throw PeerGone(prefixed(call, std::string("peer disconnected: ") + std::string(description)));
  }
  if (auto decoded = decode_api_error(description)) {
    throw ApiError(decoded->code, prefixed(call, decoded->message));
  }
  throw ApiError(ErrorCode::failure, prefixed(call, description));
}

}  // namespace meshswap::glue
