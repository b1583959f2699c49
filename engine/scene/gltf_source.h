#pragma once
// Reading a glTF file (from disk or memory): a .gltf is JSON text; a .glb is a container (12-byte header, a
// JSON chunk and an optional BIN chunk) that is split here with every length checked, so truncated
// or padded-wrong files fail with a message instead of reading past the end.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace specula::scene::detail {

struct GltfSource {
  std::string file;                  // as given, for messages
  std::filesystem::path base_dir;    // where relative URIs resolve
  std::vector<std::uint8_t> bytes;   // the whole file
  bool is_glb = false;
  std::string json_text;             // the JSON (the JSON chunk for .glb)
  std::size_t bin_chunk_size = 0;    // .glb only; 0 when there is no BIN chunk
  bool has_bin_chunk = false;
  std::size_t bin_chunk_offset = 0;  // .glb only: where the BIN chunk's data starts in `bytes`
};

GltfSource read_gltf_source(const std::filesystem::path& file);
// The same from bytes already in memory; `name` stands for the file in messages.
GltfSource gltf_source_from_bytes(std::vector<std::uint8_t> bytes, const std::string& name,
                                  const std::filesystem::path& base_dir);

}  // namespace specula::scene::detail
