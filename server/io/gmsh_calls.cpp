// gmsh_calls: the plugin loaded once, by its name on the runpath (gmsh_calls.hpp).
#include "io/gmsh_calls.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <string>

#include "io/gmsh_session.hpp"

namespace meshswap::io::detail {
namespace {

// The plugin's file name, as the build names it (server/gmsh/CMakeLists.txt).
constexpr const char* kPlugin = MESHSWAP_GMSH_CALLS_PLUGIN;

/// MESHSWAP_GMSH_PLUGIN, the plugin's path where a user keeps it elsewhere; else its name,
/// found on the runpath.
std::string plugin_path() {
  const char* path = std::getenv("MESHSWAP_GMSH_PLUGIN");
  return path != nullptr && path[0] != '\0' ? path : kPlugin;
}

std::string loader_error() {
  const char* reason = dlerror();
  return reason != nullptr ? reason : "no reason given";
}

[[noreturn]] void refuse(const std::string& plugin, const std::string& reason) {
  throw GmshUnavailable("meshswap's gmsh plugin (" + plugin + ") could not be loaded: " + reason);
}

// Loaded once and never unloaded: gmsh's state lives as long as the process.
const GmshCalls* load_plugin() {
  const std::string path = plugin_path();
  void* plugin = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (plugin == nullptr) refuse(path, loader_error());
  using Entry = const GmshCalls* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(plugin, "meshswap_gmsh_calls"));
  if (entry == nullptr) refuse(path, loader_error());
  const GmshCalls* calls = entry();
  if (calls == nullptr || calls->version != kGmshCallsVersion)
    refuse(path, "its calls are of version " + std::to_string(calls ? calls->version : 0) + ", this program's of version " +
           std::to_string(kGmshCallsVersion) + " (a plugin of another build on the library path?)");
  return calls;
}

}  // namespace

const GmshCalls& gmsh_calls() {
  static const GmshCalls* const calls = load_plugin();  // a failed load throws, and the next call tries again
  return *calls;
}

}  // namespace meshswap::io::detail
