#pragma once
// Running the built `specula` command line from the tests.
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

}  // namespace specula::test_support
