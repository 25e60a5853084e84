#pragma once
// What the dispatch targets serve: a DbMesh over a small mesh behind a generated
// MeshSkeleton, on one event loop for the whole run.
//
//   2D: the unit square, 2 triangles       3D: the unit cube, 6 tets (Kuhn)
//
// Every input starts from the same pristine mesh, but it is not rebuilt from MeshData for
// every input: one MeshInstance per dimension lives for the run, and ServedMesh copy-assigns
// the pristine database (built once) into it and forgets its iterators. The DbMesh and its
// skeleton are new for every input (the skeleton keeps work arrays between calls).
//
// Mesh.load and Mesh.save name files where the server runs (the fuzzer would write anywhere
// it can): the targets never send them (is_file_method).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <kj/async.h>

#include "api/db_mesh.hpp"
#include "mesh.capnp.h"
#include "mesh.glue.hpp"

namespace meshswap::fuzz {

/// The Mesh methods, ordinals 0..kMeshMethods-1 (kMeshMethodNames order = the IDL's ordinals).
inline constexpr auto kMeshMethods = static_cast<std::uint16_t>(idl::glue::kMeshMethodNames.size());
/// load (@2) and save (@3).
inline bool is_file_method(std::uint16_t method) { return method == 2 || method == 3; }
/// streamCavities, declared `-> stream`: once a call of it fails, capnp fails every later call
/// on the capability with the same exception (Capability::Server::DispatchCallResult::isStreaming).
inline bool is_streaming_method(std::uint16_t method) {
  return method < kMeshMethods && std::string_view(idl::glue::kMeshMethodNames[method]) == "streamCavities";
}

/// The event loop of the run (made on first use, never destroyed).
kj::WaitScope& wait_scope();

/// MeshDb::problems() but those of classification ("... classified ...", "... model
/// entity ..."): the Mesh interface alone may leave a new facet on the boundary unclassified
/// (Relations sets classification), but no call may break conformity, orientation or adjacency.
std::vector<std::string> structural_problems(const db::MeshDb& db);

/// The pristine mesh of dimension 2 or 3 (a fresh from_mesh_data of the fixture, built once).
const db::MeshDb& pristine(int dim);

/// The mesh of dimension 2 or 3, reset to pristine(dim) (no iterators), and a new skeleton's
/// capability on it. One at a time: the instance is shared by every ServedMesh of that dimension.
struct ServedMesh {
  explicit ServedMesh(int dim);
  std::shared_ptr<api::DbMesh> impl;
  idl::Mesh::Client client;
};

}  // namespace meshswap::fuzz
