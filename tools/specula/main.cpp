// specula: one command line for every tool of the engine; each subcommand is documented in docs/commands/NAME.md.
#include <fmt/format.h>

#include <csignal>
#include <cstdio>
#include <exception>

#include "command_registry.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/malloc_tuning.h"
#include "core/printable_line.h"
#include "gpu/instance.h"

namespace {

// Ctrl-C during a bake or benchmark: remove the temporary files of writes in progress, so no
// partial output is left behind, then exit with the conventional 128+SIGINT.
extern "C" void on_interrupt(int) {
  specula::remove_pending_temporary_files();
  std::_Exit(130);
}

}  // namespace

int main(int argc, char** argv) {
  specula::apply_malloc_tuning();
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);

  CLI::App app{"specula: real-time reflections, measured against ray-traced ground truth"};
  app.require_subcommand(1);
  int exit_code = 0;
  for (auto& setup : specula::cli::registered_commands()) setup(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const specula::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", specula::printable_line(e.what()).c_str());
    return 1;
  }
  if (const std::size_t n = specula::gpu::process_validation_message_count(); n > 0) {
    std::fprintf(stderr, "error: %zu Vulkan validation message%s (printed above)\n", n, n == 1 ? "" : "s");
    return exit_code != 0 ? exit_code : 3;
  }
  return exit_code;
}
