#include "ecs/component_column.h"

#include <algorithm>
#include <cassert>

namespace specula::ecs {

std::span<const Removal> removals_after(const std::vector<Removal>& log, Tick since) {
  const auto first = std::upper_bound(log.begin(), log.end(), since,
                                      [](Tick t, const Removal& r) { return t < r.tick; });
  return {first, log.end()};
}

void trim_removals(std::vector<Removal>& log, Tick up_to) {
  const auto first_kept = std::upper_bound(log.begin(), log.end(), up_to,
                                           [](Tick t, const Removal& r) { return t < r.tick; });
  log.erase(log.begin(), first_kept);
}

void ComponentColumn::set_sparse(std::uint32_t index, std::uint32_t pos) {
  const std::size_t page = index >> kPageBits;
  if (page >= pages_.size()) pages_.resize(page + 1);
  if (!pages_[page]) {
    pages_[page] = std::make_unique<std::uint32_t[]>(kPageSize);
    std::fill_n(pages_[page].get(), kPageSize, kAbsent);
  }
  pages_[page][index & kPageMask] = pos;
}

std::uint32_t ComponentColumn::push_entry(Entity entity, Tick tick) {
  assert(find_index(entity.index) == kAbsent);
  const auto pos = static_cast<std::uint32_t>(entities_.size());
  entities_.push_back(entity);
  added_.push_back(tick);
  changed_.push_back(tick);
  if (tick > last_changed_) last_changed_ = tick;
  set_sparse(entity.index, pos);
  return pos;
}

void ComponentColumn::swap_remove_entry(std::uint32_t pos, Tick tick) {
  const Entity removed = entities_[pos];
  const auto last = static_cast<std::uint32_t>(entities_.size() - 1);
  if (pos != last) {
    entities_[pos] = entities_[last];
    added_[pos] = added_[last];
    changed_[pos] = changed_[last];
    set_sparse(entities_[pos].index, pos);
  }
  entities_.pop_back();
  added_.pop_back();
  changed_.pop_back();
  set_sparse(removed.index, kAbsent);
  assert(removals_.empty() || removals_.back().tick <= tick);
  removals_.push_back(Removal{removed, tick});
  note_changed(tick);  // a removal is a change of the set, for any_changed_since
}

}  // namespace specula::ecs
