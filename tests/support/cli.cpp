#include "support/cli.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <thread>

#include "support/files.h"

namespace specula::test_support {
namespace {

std::string_view variable_name(std::string_view entry) { return entry.substr(0, entry.find('=')); }

// This process's environment less the variables named in `unset`, with the entries of `overrides`
// (NAME=value) set.
std::vector<std::string> child_environment(const std::vector<std::string>& overrides,
                                           const std::vector<std::string>& unset = {}) {
  std::vector<std::string> out;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string_view entry(*e);
    const bool overridden = std::any_of(overrides.begin(), overrides.end(), [&](const std::string& o) {
      return variable_name(o) == variable_name(entry);
    });
    const bool removed = std::find(unset.begin(), unset.end(), variable_name(entry)) != unset.end();
    if (!overridden && !removed) out.emplace_back(entry);
  }
  out.insert(out.end(), overrides.begin(), overrides.end());
  return out;
}

// argv/envp for posix_spawn: pointers into `strings`, null-terminated.
std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// What both ways of starting specula share: the binary, its argument and environment strings,
// and a stderr file of the child's own (mkostemp names it).
struct Launch {
  std::string binary = std::string(SPECULA_BINARY_DIR) + "/specula";
  std::vector<std::string> argv_strings, env_strings;
  std::string err_path;
  int err_fd = -1;
};

Launch prepare_launch(const std::vector<std::string>& args, const std::vector<std::string>& env,
                      const Program* program = nullptr) {
  Launch l;
  if (program) l.binary = program->binary.string();
  l.argv_strings = {l.binary};
  l.argv_strings.insert(l.argv_strings.end(), args.begin(), args.end());
  l.env_strings = child_environment(env, program ? program->unset : std::vector<std::string>{});
  const std::filesystem::path directory = std::filesystem::path(SPECULA_BINARY_DIR) / "test-output";
  std::filesystem::create_directories(directory);
  l.err_path = (directory / "specula-stderr-XXXXXX").string();
  l.err_fd = ::mkostemp(l.err_path.data(), O_CLOEXEC);
  if (l.err_fd < 0) throw std::runtime_error("cannot create a file in " + directory.string() + ": " + std::strerror(errno));
  return l;
}

}  // namespace

CliResult run_specula(const std::vector<std::string>& args, const std::vector<std::string>& env) {
  return run_program({.binary = std::string(SPECULA_BINARY_DIR) + "/specula", .args = args, .env = env});
}

CliResult run_program(const Program& program) {
  // stderr into a file of the child's own, stdout through a pipe.
  Launch launch = prepare_launch(program.args, program.env, &program);
  const std::string& binary = launch.binary;
  const std::string& err_path = launch.err_path;
  const int err_fd = launch.err_fd;
  const std::vector<char*> argv = c_strings(launch.argv_strings), envp = c_strings(launch.env_strings);
  int out_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) {
    ::close(err_fd);
    std::filesystem::remove(err_path);
    throw std::runtime_error(std::string("pipe2 failed: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  ::posix_spawn_file_actions_init(&actions);
  ::posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  ::posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
  if (!program.directory.empty()) ::posix_spawn_file_actions_addchdir_np(&actions, program.directory.c_str());
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), envp.data());
  ::posix_spawn_file_actions_destroy(&actions);
  ::close(out_pipe[1]);
  ::close(err_fd);
  if (spawned != 0) {
    ::close(out_pipe[0]);
    std::filesystem::remove(err_path);
    throw std::runtime_error("cannot run " + binary + ": " + std::strerror(spawned));
  }

  CliResult result;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(out_pipe[0], buffer, sizeof buffer);
    if (n > 0) result.out.append(buffer, size_t(n));
    else if (n == 0 || errno != EINTR) break;
  }
  ::close(out_pipe[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.err = read_text(err_path);
  std::filesystem::remove(err_path);
  return result;
}

SpeculaChild spawn_specula(const std::vector<std::string>& args) {
  Launch launch = prepare_launch(args, {});
  const std::string& binary = launch.binary;
  const std::string& err_path = launch.err_path;
  const int err_fd = launch.err_fd;
  const std::vector<char*> argv = c_strings(launch.argv_strings), envp = c_strings(launch.env_strings);
  posix_spawn_file_actions_t actions;
  ::posix_spawn_file_actions_init(&actions);
  ::posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  ::posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
  SpeculaChild child{.stderr_path = err_path};
  const int spawned = ::posix_spawn(&child.pid, binary.c_str(), &actions, nullptr, argv.data(), envp.data());
  ::posix_spawn_file_actions_destroy(&actions);
  ::close(err_fd);
  if (spawned != 0) {
    std::filesystem::remove(err_path);
    throw std::runtime_error("cannot run " + binary + ": " + std::strerror(spawned));
  }
  return child;
}

bool catches_sigint_within(pid_t pid, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(status, line);)
      if (line.starts_with("SigCgt:") && (std::stoull(line.substr(7), nullptr, 16) >> (SIGINT - 1)) & 1u) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace specula::test_support
