#pragma once
// Number formatting shared by writers and messages (internal to io/).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace meshswap::io::detail {

/// Shortest decimal text that reads back (strtod) to exactly `value` ("0.1", "1e-300", "-0").
std::string format_double(double value);

/// At most `max` characters of a file's text for a message, bytes outside printable ASCII
/// as \xNN, "..." if cut.
std::string excerpt(std::string_view text, std::size_t max = 40);

/// "a b c" for a list of vertex indices.
std::string join_indices(std::span<const std::uint32_t> values);

}  // namespace meshswap::io::detail
