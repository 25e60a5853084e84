// DbMesh: load and save, through server/io (gmsh for reading, our writers for writing).
#include <string>

#include "api/db_mesh.hpp"
#include "api/mesh_file.hpp"
#include "db/convert.hpp"
#include "db/error.hpp"
#include "io/mesh_io.hpp"

namespace meshswap::api {

using db::DbError;
using db::ErrorCode;

namespace {

void expect_no_options(std::string_view options, const char* call) {
  if (!options.empty()) throw DbError(ErrorCode::not_supported, call, "options '" + std::string(options) + "'");
}

}  // namespace

void DbMesh::load(std::uint64_t set, std::string_view name, std::string_view options) {
  const char* call = "load";
  expect_no_options(options, call);
  if (!db().sets().is_root(live_set(set, call))) {
    throw DbError(ErrorCode::not_supported, call, "a mesh loads into the root set only");
  }
  if (db().count(db::EntityType::vertex) != 0) {
    throw DbError(ErrorCode::mesh_already_loaded, call, "the mesh is not empty");
  }
  const std::string file(name);
  try {
    db() = read_database(file);
    instance_->iterators().clear();
    instance_->cavity_streams().clear();
  } catch (const io::MeshFileError& e) {
    throw_load_failure(file, e, call);
  }
}

void DbMesh::save(std::uint64_t set, std::string_view name, std::string_view options) {
  const char* call = "save";
  const io::OutputFormat format = save_format(options, call);
  if (!db().sets().is_root(live_set(set, call))) {
    throw DbError(ErrorCode::not_supported, call, "only the whole mesh (the root set) is saved");
  }
  try {
    io::write_mesh(db::to_mesh_data_borrowing_points(db()), std::string(name), format);  // db unchanged while written
  } catch (const io::MeshFileError& e) {
    throw DbError(ErrorCode::file_write_error, call, e.what());
  }
}

}  // namespace meshswap::api
