#pragma once
// GmshSession: gmsh's API is one global state. Every use of it (reading files, generating
// meshes) holds a GmshSession for its duration; the first one loads gmsh (gmsh_calls.hpp)
// and initializes it quietly, the last one finalizes it. The first throws GmshUnavailable if
// gmsh cannot be loaded or started. Not thread-safe: gmsh itself is not.
#include <stdexcept>

namespace meshswap::io {

/// gmsh is needed and cannot be loaded (its plugin or gmsh's libraries are missing) or started.
class GmshUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GmshSession {
 public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

  /// Removes every model from gmsh's state, so the next use starts from nothing.
  static void clear_models();
};

}  // namespace meshswap::io
