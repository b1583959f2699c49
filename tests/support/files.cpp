#include "support/files.h"

#include <fstream>
#include <iterator>

namespace specula::test_support {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace specula::test_support
