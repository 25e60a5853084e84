#pragma once
// A mesh file into the database, with every check a user's file gets: the reader's (io/), then
// the database's own (MeshDb::problems). The one way a file becomes a MeshDb, for the command
// line, the interface's Mesh.load and the server's --mesh.
#include <filesystem>
#include <string_view>

#include "db/mesh_db.hpp"
#include "io/mesh_io.hpp"

namespace meshswap::api {

/// Throws io::MeshFileError naming the file and the reason; *report (if given) says what the
/// reader changed.
db::MeshDb read_database(const std::filesystem::path& file, io::ReadReport* report = nullptr);

/// The database of a mesh read_mesh gave for `file`, with the sort of its cell facets the
/// read handed on (the coordinates copied: `data` stays whole, for a reader beside); a
/// DbError becomes a MeshFileError naming the file.
db::MeshDb database_of(const io::MeshData& data, io::CellFacetSort sort, const std::filesystem::path& file);

/// Mesh.load's failure to read `file`, as the interface's error naming `call`: file_not_found
/// when there is no such file, failure otherwise (on every database).
[[noreturn]] void throw_load_failure(const std::filesystem::path& file, const io::MeshFileError& e, const char* call);

/// Mesh.save's options: "" (the format of the file's extension) or "format=F" (F: msh41,
/// msh22, vtk, vtu, mesh); another is a DbError(not_supported) naming `call`.
io::OutputFormat save_format(std::string_view options, const char* call);

}  // namespace meshswap::api
