#pragma once
// A whole file's bytes, for files read at once (results, caches, content hashes).
#include <filesystem>
#include <string>

namespace specula {

// Throws InputError naming the path when it cannot be opened or read.
std::string read_whole_file(const std::filesystem::path& path);

}  // namespace specula
