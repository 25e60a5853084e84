#include "db/tag_store.hpp"

#include <algorithm>

#include "db/error.hpp"

namespace meshswap::db {

std::size_t tag_value_bytes(TagType type) {
  switch (type) {
    case TagType::integer: return 4;
    case TagType::real: return 8;
    case TagType::handle: return 8;
    case TagType::bytes: return 1;
  }
  return 1;
}

TagId TagStore::create(const std::string& name, TagType type, std::uint32_t size) {
  if (name.empty()) throw DbError(ErrorCode::invalid_argument, "createTag", "empty tag name");
  if (size == 0) throw DbError(ErrorCode::invalid_argument, "createTag", "tag '" + name + "' of size 0");
  if (find(name)) throw DbError(ErrorCode::tag_already_exists, "createTag", "tag '" + name + "' exists");
  tags_.push_back(Tag{TagInfo{name, type, size, true}, {}});
  return static_cast<TagId>(tags_.size());
}

void TagStore::destroy(TagId tag, bool forced) {
  Tag& t = live_tag(tag, "destroyTag");
  if (!t.values.empty() && !forced) {
    throw DbError(ErrorCode::tag_in_use, "destroyTag",
                  "tag '" + t.info.name + "' is set on " + std::to_string(t.values.size()) + " entities");
  }
  t.values.clear();
  t.info.alive = false;
}

std::optional<TagId> TagStore::find(const std::string& name) const {
  for (std::size_t i = 0; i < tags_.size(); ++i) {
    if (tags_[i].info.alive && tags_[i].info.name == name) return static_cast<TagId>(i + 1);
  }
  return std::nullopt;
}

const TagInfo& TagStore::info(TagId tag, const char* call) const { return live_tag(tag, call).info; }

TagStore::Tag& TagStore::live_tag(TagId tag, const char* call) {
  return const_cast<Tag&>(static_cast<const TagStore*>(this)->live_tag(tag, call));
}

const TagStore::Tag& TagStore::live_tag(TagId tag, const char* call) const {
  if (tag == 0 || tag > tags_.size() || !tags_[tag - 1].info.alive) {
    throw DbError(ErrorCode::invalid_tag_handle, call, "no tag with id " + std::to_string(tag));
  }
  return tags_[tag - 1];
}

void TagStore::set(TagId tag, Handle owner, TagType type, std::span<const std::byte> bytes,
                   const char* call) {
  Tag& t = live_tag(tag, call);
  if (t.info.type != type) {
    throw DbError(ErrorCode::invalid_argument, call, "tag '" + t.info.name + "' has another type");
  }
  const std::size_t expected = t.info.size * tag_value_bytes(type);
  if (bytes.size() != expected) {
    throw DbError(ErrorCode::bad_array_size, call,
                  "tag '" + t.info.name + "' takes " + std::to_string(expected) + " bytes, got " +
                      std::to_string(bytes.size()));
  }
  t.values[owner.value].assign(bytes.begin(), bytes.end());
}

std::span<const std::byte> TagStore::get(TagId tag, Handle owner, TagType type, const char* call) const {
  const Tag& t = live_tag(tag, call);
  if (t.info.type != type) {
    throw DbError(ErrorCode::invalid_argument, call, "tag '" + t.info.name + "' has another type");
  }
  auto it = t.values.find(owner.value);
  if (it == t.values.end()) {
    throw DbError(ErrorCode::tag_not_found, call, "entity carries no value of tag '" + t.info.name + "'");
  }
  return it->second;
}

bool TagStore::has(TagId tag, Handle owner) const {
  const Tag& t = live_tag(tag, "hasTag");
  return t.values.count(owner.value) != 0;
}

void TagStore::remove(TagId tag, Handle owner, const char* call) {
  Tag& t = live_tag(tag, call);
  if (t.values.erase(owner.value) == 0) {
    throw DbError(ErrorCode::tag_not_found, call, "entity carries no value of tag '" + t.info.name + "'");
  }
}

void TagStore::forget(Handle owner) {
  for (Tag& t : tags_) {
    if (!t.values.empty()) t.values.erase(owner.value);
  }
}

std::vector<TagId> TagStore::tags_on(Handle owner) const {
  std::vector<TagId> out;
  for (std::size_t i = 0; i < tags_.size(); ++i) {
    if (tags_[i].info.alive && tags_[i].values.count(owner.value)) out.push_back(static_cast<TagId>(i + 1));
  }
  return out;
}

}  // namespace meshswap::db
