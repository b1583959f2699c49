#pragma once
// Runs the built `specula` binary with arguments and captures stdout and the exit code.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace specula::testing {

struct RunResult {
  int exit_code = -1;
  std::string out;
};

// `env` is prepended to the command line as shell assignments, e.g. "SPECULA_ADAPTER=x".
inline RunResult run_specula(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " " + std::string(SPECULA_BINARY_DIR) + "/specula " + args + " 2>/dev/null";
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

}  // namespace specula::testing
