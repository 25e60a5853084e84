#include "io/gmsh_session.hpp"

#include <string>

#include "io/gmsh_calls.hpp"

namespace meshswap::io {
namespace {
int open_sessions = 0;
}

GmshSession::GmshSession() {
  if (open_sessions > 0) {
    ++open_sessions;
    return;
  }
  std::string reason;
  if (!detail::gmsh_calls().initialize(&reason)) throw GmshUnavailable("gmsh could not be started: " + reason);
  open_sessions = 1;
}

GmshSession::~GmshSession() {
  if (--open_sessions == 0) detail::gmsh_calls().finalize();
}

void GmshSession::clear_models() { detail::gmsh_calls().clear_models(); }

}  // namespace meshswap::io
