#pragma once
// Where the data `specula` reads at run time (shaders/, scenes/) is found. An installed tree keeps
// it in PREFIX/share/specula beside PREFIX/bin; it is found from the running executable, so a
// prefix that is moved or copied elsewhere still works. A build tree has no such folder next to
// its binaries and reads the source tree the build was made from.
//
//   data_directory("shaders", SOURCE_DEFAULT)   // PREFIX/share/specula/shaders, else SOURCE_DEFAULT
#include <filesystem>
#include <string_view>

namespace specula {

// The installed data folder (PREFIX/share/specula) of the running executable, or empty when the
// executable is not in an installed tree.
std::filesystem::path installed_data_root();

// `name` under installed_data_root() when there is one, else `source_default`.
std::filesystem::path data_directory(std::string_view name, const std::filesystem::path& source_default);

}  // namespace specula
