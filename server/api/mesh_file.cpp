#include "api/mesh_file.hpp"

#include <utility>

#include "db/convert.hpp"
#include "db/error.hpp"

namespace meshswap::api {

namespace {

// read_mesh checked every invariant of io/mesh_data.hpp, from which from_mesh_data makes a
// valid database (its tests hold it to MeshDb::problems(), which would cost here about as
// long as reading the file).
template <typename Data>
db::MeshDb checked_database(Data&& data, io::CellFacetSort sort, const std::filesystem::path& file) {
  try {
    return db::from_mesh_data(std::forward<Data>(data), std::move(sort));
  } catch (const db::DbError& e) {
    throw io::MeshFileError(file, e.what());
  }
}

}  // namespace

db::MeshDb read_database(const std::filesystem::path& file, io::ReadReport* report) {
  io::CellFacetSort sort;
  io::MeshData data = io::read_mesh(file, report, {.sort = &sort});
  return checked_database(std::move(data), std::move(sort), file);
}

db::MeshDb database_of(const io::MeshData& data, io::CellFacetSort sort, const std::filesystem::path& file) {
  return checked_database(data, std::move(sort), file);
}

void throw_load_failure(const std::filesystem::path& file, const io::MeshFileError& e, const char* call) {
  const bool missing = !std::filesystem::exists(file);
  throw db::DbError(missing ? db::ErrorCode::file_not_found : db::ErrorCode::failure, call, e.what());
}

io::OutputFormat save_format(std::string_view options, const char* call) {
  if (options.empty()) return io::OutputFormat::by_extension;
  constexpr std::string_view prefix = "format=";
  const auto format = options.starts_with(prefix) ? io::parse_output_format(options.substr(prefix.size())) : std::nullopt;
  if (!format)
    throw db::DbError(db::ErrorCode::not_supported, call,
                      "options '" + std::string(options) + "' (\"\" or \"format=F\", F one of " +
                          io::output_format_names() + ")");
  return *format;
}

}  // namespace meshswap::api
