#include "core/whole_file.h"

#include <fstream>
#include <sstream>

#include "core/error.h"

namespace specula {

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open the file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "cannot read the file");
  return std::move(bytes).str();
}

}  // namespace specula
