#pragma once
// Reading back, in the tests, the files that the code under test (or the test itself) wrote.
#include <filesystem>
#include <string>

namespace specula::test_support {

// The whole file, byte for byte (binary files too); "" when it cannot be read.
std::string read_text(const std::filesystem::path& path);

}  // namespace specula::test_support
