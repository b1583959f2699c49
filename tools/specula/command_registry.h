#pragma once
// Subcommands register themselves: a cmd_*.cpp file defines one static SpeculaCommand whose setup
// function adds a CLI11 subcommand and sets its callback. main.cpp only parses and dispatches.
#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace specula::cli {

// Result of a subcommand: the process exit code (0 success, 1 failure, 2 bad input).
using CommandSetup = std::function<void(CLI::App& app, int& exit_code)>;

struct SpeculaCommand {
  explicit SpeculaCommand(CommandSetup setup);
};

std::vector<CommandSetup>& registered_commands();

}  // namespace specula::cli
