#pragma once
// Misuse of the World (a stale id, a missing component, a structural change during a query) is a
// programming error, reported as EcsError with the operation, the component type and the entity.
#include <stdexcept>
#include <string>
#include <string_view>

#include "ecs/entity.h"

namespace specula::ecs {

class EcsError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// "5v2" for index 5, generation 2; "null" for kNullEntity.
std::string to_string(Entity entity);

// Throws EcsError("ecs: <operation><<type>>(<entity>): <problem>").
[[noreturn]] void throw_ecs_error(std::string_view operation, std::string_view type, Entity entity,
                                  std::string_view problem);

}  // namespace specula::ecs
