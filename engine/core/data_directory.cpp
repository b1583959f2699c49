#include "core/data_directory.h"

#include <system_error>

#ifndef SPECULA_DATA_FROM_BINDIR
#define SPECULA_DATA_FROM_BINDIR "../share/specula"
#endif

namespace specula {

std::filesystem::path installed_data_root() {
  std::error_code error;
  // /proc/self/exe names the executable itself, wherever the prefix now lies and however it was
  // started (a PATH lookup, a symbolic link, a relative path from another directory).
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  const std::filesystem::path root = (exe.parent_path() / SPECULA_DATA_FROM_BINDIR).lexically_normal();
  // The marker file the install rules write, so that an unrelated share/specula beside a build
  // tree's binaries is never taken for an installed tree.
  if (!std::filesystem::is_regular_file(root / "specula-data", error)) return {};
  return root;
}

std::filesystem::path data_directory(std::string_view name, const std::filesystem::path& source_default) {
  static const std::filesystem::path root = installed_data_root();
  return root.empty() ? source_default : root / name;
}

}  // namespace specula
