// The plugin's table (io/gmsh_calls.hpp): each call guarded, so that nothing gmsh or a copy
// throws crosses into the program; it comes back as the reason.
#include <gmsh.h>

#include <exception>
#include <string>

#include "gmsh_plugin.hpp"
#include "io/gmsh_calls.hpp"

namespace meshswap::gmsh_plugin {
namespace {

using io::detail::GmshCalls;

template <typename Call>
bool guarded(std::string* reason, Call call) {
  try {
    call();
    return true;
  } catch (const std::exception& e) {
    *reason = e.what();
  } catch (...) {
    *reason = "gmsh threw something that is not an exception";
  }
  return false;
}

bool initialize(std::string* reason) {
  return guarded(reason, [] {
    gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
    gmsh::option::setNumber("General.Terminal", 0);   // gmsh prints nothing of its own
    gmsh::option::setNumber("General.Verbosity", 1);  // errors only, into the logger
  });
}

void finalize() {
  std::string ignored;
  guarded(&ignored, [] { gmsh::finalize(); });
}

void clear_models() {
  std::string ignored;
  guarded(&ignored, [] { gmsh::clear(); });
}

bool open(const std::string& file, GmshModel* model, std::string* reason) {
  return guarded(reason, [&] { *model = open_file(file); });
}

int nodes(int type) {
  std::string ignored;
  int count = 0;
  guarded(&ignored, [&] { count = nodes_per_type(type); });
  return count;
}

bool mesh(const io::GmshShape& shape, GmshModel* model, std::string* reason) {
  return guarded(reason, [&] { *model = mesh_shape(shape); });
}

constexpr GmshCalls kCalls{io::detail::kGmshCallsVersion, initialize, finalize, clear_models, open, nodes, mesh};

}  // namespace
}  // namespace meshswap::gmsh_plugin

extern "C" const meshswap::io::detail::GmshCalls* meshswap_gmsh_calls() { return &meshswap::gmsh_plugin::kCalls; }
