#include "command_registry.h"

namespace specula::cli {

std::vector<CommandSetup>& registered_commands() {
  static std::vector<CommandSetup> commands;
  return commands;
}

SpeculaCommand::SpeculaCommand(CommandSetup setup) { registered_commands().push_back(std::move(setup)); }

}  // namespace specula::cli
