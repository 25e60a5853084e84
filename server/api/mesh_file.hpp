#pragma once
// A mesh file into the database, with every check a user's file gets: the reader's (io/), then
// the database's own (MeshDb::problems). The one way a file becomes a MeshDb, for the command
// line, the interface's Mesh.load and the server's --mesh.
#include <filesystem>

#include "db/mesh_db.hpp"
#include "io/mesh_io.hpp"

namespace meshswap::api {

/// Throws io::MeshFileError naming the file and the reason; *report (if given) says what the
/// reader changed.
db::MeshDb read_database(const std::filesystem::path& file, io::ReadReport* report = nullptr);

}  // namespace meshswap::api
