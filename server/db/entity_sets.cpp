#include "db/entity_sets.hpp"

#include <algorithm>

namespace meshswap::db {

EntitySets::EntitySets() {
  sets_.resize(1);
  root_ = slots_.handle(slots_.allocate());
}

Handle EntitySets::create() {
  const std::uint32_t slot = slots_.allocate();
  if (slot >= sets_.size()) sets_.resize(slot + 1);
  sets_[slot] = Set{};
  return slots_.handle(slot);
}

void EntitySets::destroy(Handle s) {
  sets_[s.index()] = Set{};
  slots_.release(s.index());
}

bool EntitySets::add(Handle s, Handle e) {
  Set& set = sets_[s.index()];
  if (!set.lookup.insert(e.value).second) return false;
  set.order.push_back(e);
  return true;
}

bool EntitySets::remove(Handle s, Handle e) {
  Set& set = sets_[s.index()];
  if (set.lookup.erase(e.value) == 0) return false;
  set.order.erase(std::find(set.order.begin(), set.order.end(), e));
  return true;
}

bool EntitySets::contains(Handle s, Handle e) const { return sets_[s.index()].lookup.count(e.value) != 0; }

const std::vector<Handle>& EntitySets::members(Handle s, const std::function<bool(Handle)>& entity_live) {
  Set& set = sets_[s.index()];
  auto dead = [&](Handle e) { return !entity_live(e); };
  for (Handle e : set.order) {
    if (dead(e)) set.lookup.erase(e.value);
  }
  set.order.erase(std::remove_if(set.order.begin(), set.order.end(), dead), set.order.end());
  return set.order;
}

}  // namespace meshswap::db
