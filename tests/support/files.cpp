#include "support/files.h"

#include <unistd.h>

#include <fstream>
#include <iterator>

namespace specula::test_support {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::filesystem::path scratch_path(std::string_view name) {
  // The process id goes before the extension, which says what the file is to readers and writers.
  const std::filesystem::path n(name);
  return std::filesystem::temp_directory_path() /
         ("specula-" + n.stem().string() + "-" + std::to_string(::getpid()) + n.extension().string());
}

}  // namespace specula::test_support
