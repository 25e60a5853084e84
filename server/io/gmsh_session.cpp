#include "io/gmsh_session.hpp"

#include <gmsh.h>

namespace meshswap::io {
namespace {
int open_sessions = 0;
}

GmshSession::GmshSession() {
  if (open_sessions++ == 0) {
    gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
    gmsh::option::setNumber("General.Terminal", 0);  // gmsh prints nothing of its own
    gmsh::option::setNumber("General.Verbosity", 1); // errors only, into the logger
  }
}

GmshSession::~GmshSession() {
  if (--open_sessions == 0) gmsh::finalize();
}

void GmshSession::clear_models() { gmsh::clear(); }

}  // namespace meshswap::io
