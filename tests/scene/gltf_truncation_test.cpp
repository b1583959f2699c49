// Truncated copies of valid files are rejected with InputError, never a crash or another exception
// (run under ASan/UBSan to make "never a crash" mean "no invalid read" too).
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/printable_line.h"
#include "scene/gltf_import.h"
#include "scene/gltf_test_support.h"
#include "support/files.h"

namespace specula::scene::test {
namespace {

using test_support::read_text;

// Every length up to this is tried, then a spread of longer ones: the headers and the start of the
// JSON are where parsers go wrong, and the rest is sampled to keep the test at a few seconds.
constexpr std::size_t kEveryLengthUpTo = 256;
constexpr std::size_t kSampledLengths = 64;

std::vector<std::size_t> truncation_lengths(std::size_t size) {
  std::vector<std::size_t> lengths;
  for (std::size_t n = 0; n < std::min(size, kEveryLengthUpTo); ++n) lengths.push_back(n);
  for (std::size_t k = 0; k < kSampledLengths && size > kEveryLengthUpTo; ++k)
    lengths.push_back(kEveryLengthUpTo + (size - kEveryLengthUpTo) * k / kSampledLengths);
  lengths.push_back(size - 1);
  return lengths;
}

bool is_space_only(const std::string& text) { return text.find_first_not_of(" \t\r\n") == std::string::npos; }

void check_truncations(const std::filesystem::path& source, const std::filesystem::path& dir, const std::string& name) {
  const std::string bytes = read_text(source);
  ASSERT_FALSE(bytes.empty()) << source;
  const auto file = dir / name;
  for (std::size_t length : truncation_lengths(bytes.size())) {
    write_text(file, bytes.substr(0, length));
    try {
      import_gltf(file);
      // Only cutting trailing whitespace off a .gltf leaves a valid file.
      EXPECT_TRUE(is_space_only(bytes.substr(length))) << name << " truncated to " << length << " bytes was accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(file.string()), std::string::npos) << printable_line(message);
      // One short printable line, whatever the cut leaves unterminated (a data URI, a string).
      EXPECT_LE(message.size(), kMaxErrorLineBytes) << name << " cut to " << length << ": " << printable_line(message);
      EXPECT_EQ(printable_line(message, message.size()), message) << "not printable: " << printable_line(message);
    }
  }
}

TEST(GltfTruncation, TruncatedGlbIsRejected) {
  ASSERT_EQ(missing_data_message(), "");
  check_truncations(kModelDir / "BoxTextured-glTF-Binary/BoxTextured.glb", fresh_temp_dir("glb"), "cut.glb");
}

TEST(GltfTruncation, TruncatedEmbeddedGltfIsRejected) {
  ASSERT_EQ(missing_data_message(), "");
  check_truncations(kModelDir / "BoxTextured-glTF-Embedded/BoxTextured.gltf", fresh_temp_dir("embedded"), "cut.gltf");
}

TEST(GltfTruncation, TruncatedExternalBufferAndImageAreRejected) {
  ASSERT_EQ(missing_data_message(), "");
  const auto dir = fresh_temp_dir("external");
  for (const char* name : {"BoxTextured.gltf", "BoxTextured0.bin", "CesiumLogoFlat.png"})
    std::filesystem::copy(kModelDir / "BoxTextured-glTF" / name, dir);
  const auto gltf = dir / "BoxTextured.gltf";
  for (const char* name : {"BoxTextured0.bin", "CesiumLogoFlat.png"}) {
    const std::string original = read_text(dir / name);
    // Not size - 1 for the PNG: that cuts only the trailing IEND chunk, after all pixel data, and
    // the image still decodes completely.
    for (std::size_t length : {std::size_t(0), std::size_t(8), original.size() / 2}) {
      write_text(dir / name, original.substr(0, length));
      EXPECT_THROW(import_gltf(gltf), InputError) << name << " cut to " << length;
    }
    if (std::string(name) == "BoxTextured0.bin") {
      write_text(dir / name, original.substr(0, original.size() - 1));
      EXPECT_THROW(import_gltf(gltf), InputError) << "buffer one byte short";
    }
    write_text(dir / name, original);
  }
  EXPECT_NO_THROW(import_gltf(gltf));
}

}  // namespace
}  // namespace specula::scene::test
