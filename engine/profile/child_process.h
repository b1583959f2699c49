#pragma once
// Running a helper program (gnuplot) as a child process, without a shell: the arguments reach
// the program exactly as given, so no file name or title can be interpreted as a command.
#include <filesystem>
#include <string>
#include <vector>

namespace specula::profile {

// Runs argv[0], looked up on PATH as execvp does, with the arguments argv and this process's
// environment; stdin is /dev/null, stdout and stderr go to `log_path` (created or truncated).
// Waits for it and returns its exit status, or 128 + the signal number when a signal ended it (the
// shell's convention). Throws std::system_error when it cannot start (code ENOENT: not on PATH).
int run_program(const std::vector<std::string>& argv, const std::filesystem::path& log_path);

// A fresh directory under std::filesystem::temp_directory_path(), removed with its contents when
// this goes out of scope.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace specula::profile
