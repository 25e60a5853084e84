// DbMesh: tags on entities and sets. A tag handle is the database's TagId (never 0).
#include <cstring>
#include <limits>
#include <string>

#include "api/db_mesh.hpp"
#include "api/idl_types.hpp"
#include "db/error.hpp"

namespace meshswap::api {

using db::DbError;
using db::ErrorCode;
using db::TagType;

namespace {

db::TagId tag_id(std::uint64_t tag, const char* call) {
  if (tag == 0 || tag > std::numeric_limits<db::TagId>::max()) {
    throw DbError(ErrorCode::invalid_tag_handle, call, "no tag with handle " + std::to_string(tag));
  }
  return static_cast<db::TagId>(tag);
}

template <typename T>
std::span<const std::byte> bytes_of(const T& value) {
  return std::as_bytes(std::span(&value, 1));
}

template <typename T>
T value_from(std::span<const std::byte> bytes) {
  T value;
  std::memcpy(&value, bytes.data(), sizeof value);
  return value;
}

}  // namespace

std::uint64_t DbMesh::createTag(std::string_view name, std::int32_t size, TagValueType type) {
  if (size <= 0) throw DbError(ErrorCode::invalid_argument, "createTag", "tag size must be positive");
  return db().tags().create(std::string(name), to_db(type), static_cast<std::uint32_t>(size));
}

void DbMesh::destroyTag(std::uint64_t tag, bool forced) { db().tags().destroy(tag_id(tag, "destroyTag"), forced); }

std::uint64_t DbMesh::getTagHandle(std::string_view name) {
  const auto found = db().tags().find(std::string(name));
  if (!found) throw DbError(ErrorCode::tag_not_found, "getTagHandle", "no tag named '" + std::string(name) + "'");
  return *found;
}

TagValueType DbMesh::getTagType(std::uint64_t tag) {
  return to_idl(db().tags().info(tag_id(tag, "getTagType"), "getTagType").type);
}

void DbMesh::set_value(std::uint64_t entity, std::uint64_t tag, TagType type, std::span<const std::byte> bytes,
                       const char* call) {
  const db::Handle owner = tag_owner(entity, call);
  db().tags().set(tag_id(tag, call), owner, type, bytes, call);
}

std::span<const std::byte> DbMesh::value_of(std::uint64_t entity, std::uint64_t tag, TagType type, const char* call) {
  const db::Handle owner = tag_owner(entity, call);
  const auto bytes = db().tags().get(tag_id(tag, call), owner, type, call);
  if (type != TagType::bytes && bytes.size() != db::tag_value_bytes(type)) {
    throw DbError(ErrorCode::bad_array_size, call, "the tag holds more than one value per entity");
  }
  return bytes;
}

void DbMesh::setIntData(std::uint64_t entity, std::uint64_t tag, std::int32_t value) {
  set_value(entity, tag, TagType::integer, bytes_of(value), "setIntData");
}

std::int32_t DbMesh::getIntData(std::uint64_t entity, std::uint64_t tag) {
  return value_from<std::int32_t>(value_of(entity, tag, TagType::integer, "getIntData"));
}

void DbMesh::setIntArrData(std::span<const std::uint64_t> entities, std::uint64_t tag,
                           std::span<const std::int32_t> values) {
  if (values.size() != entities.size()) {
    throw DbError(ErrorCode::bad_array_size, "setIntArrData", "one value per entity expected");
  }
  for (std::size_t i = 0; i < entities.size(); ++i) {
    set_value(entities[i], tag, TagType::integer, bytes_of(values[i]), "setIntArrData");
  }
}

void DbMesh::getIntArrData(std::span<const std::uint64_t> entities, std::uint64_t tag, std::vector<std::int32_t>& values) {
  values.resize(entities.size());
  for (std::size_t i = 0; i < entities.size(); ++i) {
    values[i] = value_from<std::int32_t>(value_of(entities[i], tag, TagType::integer, "getIntArrData"));
  }
}

void DbMesh::setDblData(std::uint64_t entity, std::uint64_t tag, double value) {
  set_value(entity, tag, TagType::real, bytes_of(value), "setDblData");
}

double DbMesh::getDblData(std::uint64_t entity, std::uint64_t tag) {
  return value_from<double>(value_of(entity, tag, TagType::real, "getDblData"));
}

void DbMesh::setEHData(std::uint64_t entity, std::uint64_t tag, std::uint64_t value) {
  set_value(entity, tag, TagType::handle, bytes_of(value), "setEHData");
}

std::uint64_t DbMesh::getEHData(std::uint64_t entity, std::uint64_t tag) {
  return value_from<std::uint64_t>(value_of(entity, tag, TagType::handle, "getEHData"));
}

void DbMesh::setData(std::uint64_t entity, std::uint64_t tag, std::span<const std::byte> value) {
  set_value(entity, tag, TagType::bytes, value, "setData");
}

void DbMesh::getData(std::uint64_t entity, std::uint64_t tag, std::vector<std::byte>& value) {
  const auto bytes = value_of(entity, tag, TagType::bytes, "getData");
  value.assign(bytes.begin(), bytes.end());
}

void DbMesh::rmvTag(std::uint64_t entity, std::uint64_t tag) {
  const db::Handle owner = tag_owner(entity, "rmvTag");
  db().tags().remove(tag_id(tag, "rmvTag"), owner, "rmvTag");
}

void DbMesh::getAllTags(std::uint64_t entity, std::vector<std::uint64_t>& tags) {
  const auto found = db().tags().tags_on(tag_owner(entity, "getAllTags"));
  tags.assign(found.begin(), found.end());
}

}  // namespace meshswap::api
