#include "core/cache_folder.h"

#include <cstdlib>

namespace specula {

std::filesystem::path user_cache_folder(std::string_view name) {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "specula" / name;
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "specula" / name;
  return {};
}

}  // namespace specula
