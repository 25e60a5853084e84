#pragma once
// TagStore: named, typed values attached to entities and sets (iMesh tags). A tag has a type
// and a size (values per entity; bytes for byte tags). Values are kept per (tag, handle);
// an entity's values go when the entity does (MeshDb calls forget()).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "db/handle.hpp"

namespace meshswap::db {

enum class TagType : std::uint8_t { integer = 0, real = 1, handle = 2, bytes = 3 };
std::size_t tag_value_bytes(TagType type);  // bytes per value: 4, 8, 8, 1

/// Tag ids are 1-based positions; 0 is never a tag.
using TagId = std::uint32_t;

struct TagInfo {
  std::string name;
  TagType type = TagType::integer;
  std::uint32_t size = 1;
  bool alive = false;
};

class TagStore {
 public:
  TagId create(const std::string& name, TagType type, std::uint32_t size);
  /// Refuses (tag_in_use) when entities still carry the tag, unless forced.
  void destroy(TagId tag, bool forced);
  std::optional<TagId> find(const std::string& name) const;
  const TagInfo& info(TagId tag, const char* call) const;

  void set(TagId tag, Handle owner, TagType type, std::span<const std::byte> bytes, const char* call);
  /// tag_not_found when the owner has no value for this tag.
  std::span<const std::byte> get(TagId tag, Handle owner, TagType type, const char* call) const;
  bool has(TagId tag, Handle owner) const;
  void remove(TagId tag, Handle owner, const char* call);
  /// Drops every value the owner carries (the owner is being deleted).
  void forget(Handle owner);
  /// Tags with a value on this owner.
  std::vector<TagId> tags_on(Handle owner) const;

 private:
  struct Tag {
    TagInfo info;
    std::unordered_map<std::uint64_t, std::vector<std::byte>> values;
  };
  Tag& live_tag(TagId tag, const char* call);
  const Tag& live_tag(TagId tag, const char* call) const;

  std::vector<Tag> tags_;
};

}  // namespace meshswap::db
