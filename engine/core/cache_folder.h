#pragma once
// Where caches live: $XDG_CACHE_HOME/specula/NAME, else ~/.cache/specula/NAME (the XDG base
// directory rule), else empty (no cache).
#include <filesystem>
#include <string_view>

namespace specula {

std::filesystem::path user_cache_folder(std::string_view name);

}  // namespace specula
