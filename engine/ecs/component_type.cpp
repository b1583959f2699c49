#include "ecs/component_type.h"

#include <atomic>

namespace specula::ecs::detail {

std::size_t next_type_id() {
  static std::atomic<std::size_t> next{0};
  return next.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace specula::ecs::detail
