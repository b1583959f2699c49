#pragma once
// Reading back, in the tests, the files that the code under test (or the test itself) wrote.
#include <filesystem>
#include <string>
#include <string_view>

namespace specula::test_support {

// The whole file, byte for byte (binary files too); "" when it cannot be read.
std::string read_text(const std::filesystem::path& path);

// A path under the temporary directory that names the test's `name` and this process, so that two
// checkouts running ctest at once (or two test binaries of one run) never write the same file;
// a name's extension stays last.
std::filesystem::path scratch_path(std::string_view name);

}  // namespace specula::test_support
