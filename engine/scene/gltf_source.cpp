#include "scene/gltf_source.h"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <iterator>

#include "core/error.h"

namespace specula::scene::detail {
namespace {

// GLB layout from the glTF 2.0 specification, section 4.4 "Binary glTF Layout".
constexpr std::uint32_t kGlbMagic = 0x46546C67;       // "glTF"
constexpr std::uint32_t kGlbVersion = 2;
constexpr std::size_t kGlbHeaderSize = 12;            // magic, version, length
constexpr std::size_t kGlbChunkHeaderSize = 8;        // chunkLength, chunkType
constexpr std::uint32_t kGlbChunkJson = 0x4E4F534A;   // "JSON"
constexpr std::uint32_t kGlbChunkBin = 0x004E4942;    // "BIN\0"

std::uint32_t read_u32_le(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

std::vector<std::uint8_t> read_whole_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open file");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(file.string(), "read error");
  return bytes;
}

void split_glb(GltfSource& source) {
  const auto& b = source.bytes;
  const std::string where = source.file + ": GLB";
  if (b.size() < kGlbHeaderSize) throw InputError(where, fmt::format("file of {} bytes is shorter than the 12-byte header", b.size()));
  if (read_u32_le(&b[4]) != kGlbVersion) throw InputError(where, fmt::format("version {} is not 2", read_u32_le(&b[4])));
  const std::uint32_t declared = read_u32_le(&b[8]);
  if (declared > b.size()) throw InputError(where, fmt::format("header length {} exceeds the file size {} (truncated file)", declared, b.size()));

  std::size_t offset = kGlbHeaderSize;
  for (int chunk = 0; offset < declared; ++chunk) {
    if (declared - offset < kGlbChunkHeaderSize) throw InputError(where, fmt::format("chunk {} header is truncated", chunk));
    const std::uint32_t length = read_u32_le(&b[offset]);
    const std::uint32_t type = read_u32_le(&b[offset + 4]);
    offset += kGlbChunkHeaderSize;
    if (length > declared - offset) throw InputError(where, fmt::format("chunk {} of {} bytes runs past the end ({} bytes left)", chunk, length, declared - offset));
    if (chunk == 0) {
      if (type != kGlbChunkJson) throw InputError(where, "first chunk is not JSON");
      source.json_text.assign(reinterpret_cast<const char*>(&b[offset]), length);
    } else if (chunk == 1 && type == kGlbChunkBin) {
      source.has_bin_chunk = true;
      source.bin_chunk_size = length;
      source.bin_chunk_offset = offset;
    }  // Other chunk types must be ignored (specification 4.4.3.1).
    offset += length;
  }
  if (source.json_text.empty()) throw InputError(where, "no JSON chunk");
}

}  // namespace

GltfSource read_gltf_source(const std::filesystem::path& file) {
  return gltf_source_from_bytes(read_whole_file(file), file.string(), file.parent_path());
}

GltfSource gltf_source_from_bytes(std::vector<std::uint8_t> bytes, const std::string& name,
                                  const std::filesystem::path& base_dir) {
  GltfSource source;
  source.file = name;
  source.base_dir = base_dir;
  source.bytes = std::move(bytes);
  source.is_glb = source.bytes.size() >= 4 && read_u32_le(source.bytes.data()) == kGlbMagic;
  if (source.is_glb) {
    split_glb(source);
  } else {
    source.json_text.assign(reinterpret_cast<const char*>(source.bytes.data()), source.bytes.size());
  }
  return source;
}

}  // namespace specula::scene::detail
