#pragma once
// Running the built `specula` command line from the tests.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace specula::test_support {

struct CliResult {
  int exit_code = -1;  // 128 + signal when a signal killed it
  std::string out;     // stdout
  std::string err;     // stderr
  // Both streams, stdout first: for failure messages and for checks that do not care which stream.
  std::string output() const { return out + err; }
};

// Runs SPECULA_BINARY_DIR/specula with `args` (each one argument, no shell) and waits for it.
// `env` holds NAME=value entries set on top of this process's environment. stderr goes to a file
// of its own (tests of one binary run in parallel under ctest -j), read back and removed.
CliResult run_specula(const std::vector<std::string>& args, const std::vector<std::string>& env = {});

// Any program, as run_specula runs the built one: `binary` with `args`, started in `directory`
// (empty: this process's), with the variables named in `unset` removed from its environment and
// `env` (NAME=value) set on top. For tests of an installed `specula` (no SPECULA_SHADER_DIR).
struct Program {
  std::filesystem::path binary;
  std::vector<std::string> args;
  std::vector<std::string> env = {};
  std::vector<std::string> unset = {};
  std::filesystem::path directory = {};
};
CliResult run_program(const Program& program);

// SPECULA_BINARY_DIR/specula started with `args` and left running (for signal tests): stdout is
// discarded, stderr goes to `stderr_path`, which the caller removes. Wait for it with waitpid.
struct SpeculaChild {
  pid_t pid = -1;
  std::filesystem::path stderr_path;
};
SpeculaChild spawn_specula(const std::vector<std::string>& args);

// Whether process `pid` catches SIGINT (bit SIGINT - 1 of SigCgt in /proc/PID/status) within
// `limit`: signalling before the handler is installed would be a plain kill.
bool catches_sigint_within(pid_t pid, std::chrono::seconds limit);

}  // namespace specula::test_support
