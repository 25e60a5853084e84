#pragma once
// GmshSession: gmsh's API is one global state. Every use of it (reading files, generating
// meshes) holds a GmshSession for its duration; the first one initializes gmsh quietly, the
// last one finalizes it. Not thread-safe: gmsh itself is not.
namespace meshswap::io {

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
