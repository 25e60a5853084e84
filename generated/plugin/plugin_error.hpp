#pragma once
// A schema the glue cannot serve. The message names file, interface, method and field.
#include <stdexcept>
#include <string>

namespace meshswap::plugin {

class PluginError : public std::runtime_error {
 public:
  explicit PluginError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace meshswap::plugin
