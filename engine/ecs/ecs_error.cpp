#include "ecs/ecs_error.h"

namespace specula::ecs {

std::string to_string(Entity entity) {
  if (entity.is_null()) return "null";
  return std::to_string(entity.index) + "v" + std::to_string(entity.generation);
}

void throw_ecs_error(std::string_view operation, std::string_view type, Entity entity,
                     std::string_view problem) {
  std::string message = "ecs: ";
  message += operation;
  if (!type.empty()) {
    message += '<';
    message += type;
    message += '>';
  }
  message += '(';
  message += to_string(entity);
  message += "): ";
  message += problem;
  throw EcsError(message);
}

}  // namespace specula::ecs
