#include "scene/gltf_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "core/error.h"

namespace specula::scene::detail {
namespace {

// tinygltf's image callback: keep the encoded bytes; decoding happens later with our own errors.
bool capture_encoded_image(tinygltf::Image* /*image*/, const int image_index, std::string* /*err*/, std::string* /*warn*/,
                           int /*req_width*/, int /*req_height*/, const unsigned char* bytes, int size, void* user_data) {
  auto& images = *static_cast<std::vector<std::vector<std::uint8_t>>*>(user_data);
  if (image_index < 0 || size < 0) return false;
  if (images.size() <= std::size_t(image_index)) images.resize(std::size_t(image_index) + 1);
  images[std::size_t(image_index)].assign(bytes, bytes + size);
  return true;
}

// tinygltf 2.7 refuses an indices accessor without a bufferView, which draco-compressed primitives
// have. The importer skips those primitives, so the copy of the JSON tinygltf reads drops their
// indices. Returns nullopt when the document needs no change.
std::optional<std::string> json_for_tinygltf(const nlohmann::json& document) {
  if (!document.contains("meshes")) return std::nullopt;
  nlohmann::json copy = document;
  bool changed = false;
  for (auto& mesh : copy["meshes"])
    for (auto& primitive : mesh["primitives"]) {
      const bool draco = primitive.contains("extensions") && primitive["extensions"].contains("KHR_draco_mesh_compression");
      if (draco && primitive.contains("indices")) {
        primitive.erase("indices");
        changed = true;
      }
    }
  if (!changed) return std::nullopt;
  return copy.dump();
}

void append_u32_le(std::vector<std::uint8_t>& out, std::uint32_t value) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(std::uint8_t(value >> shift));
}

// A GLB container around new JSON text and the original BIN chunk (layout: gltf_source.cpp).
std::vector<std::uint8_t> rebuild_glb(const GltfSource& source, std::string json_text) {
  constexpr std::uint32_t kMagic = 0x46546C67, kVersion = 2, kChunkJson = 0x4E4F534A, kChunkBin = 0x004E4942;
  while (json_text.size() % 4 != 0) json_text += ' ';  // the JSON chunk is padded with spaces
  const std::size_t bin_offset = source.bin_chunk_offset;
  std::vector<std::uint8_t> out;
  append_u32_le(out, kMagic);
  append_u32_le(out, kVersion);
  append_u32_le(out, 0);  // total length, patched below
  append_u32_le(out, std::uint32_t(json_text.size()));
  append_u32_le(out, kChunkJson);
  out.insert(out.end(), json_text.begin(), json_text.end());
  if (source.has_bin_chunk) {
    append_u32_le(out, std::uint32_t(source.bin_chunk_size));
    append_u32_le(out, kChunkBin);
    out.insert(out.end(), source.bytes.begin() + std::ptrdiff_t(bin_offset), source.bytes.begin() + std::ptrdiff_t(bin_offset + source.bin_chunk_size));
  }
  const auto total = std::uint32_t(out.size());
  for (int k = 0; k < 4; ++k) out[8 + std::size_t(k)] = std::uint8_t(total >> (8 * k));
  return out;
}

}  // namespace

void fail_at(const std::string& file, const std::string& pointer, const std::string& what) {
  throw InputError(file + ": " + pointer, what);
}

LoadedModel load_gltf_model(const GltfSource& source, const nlohmann::json& document) {
  LoadedModel loaded;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&capture_encoded_image, &loaded.encoded_images);
  std::string error, warning;
  const std::string base_dir = source.base_dir.empty() ? std::string(".") : source.base_dir.string();
  const std::optional<std::string> changed_json = json_for_tinygltf(document);
  const std::string& json_text = changed_json ? *changed_json : source.json_text;
  bool ok = false;
  if (source.is_glb) {
    const std::vector<std::uint8_t> rebuilt = changed_json ? rebuild_glb(source, *changed_json) : std::vector<std::uint8_t>{};
    const auto& glb = changed_json ? rebuilt : source.bytes;
    ok = loader.LoadBinaryFromMemory(&loaded.model, &error, &warning, glb.data(), unsigned(glb.size()), base_dir);
  } else {
    ok = loader.LoadASCIIFromString(&loaded.model, &error, &warning, json_text.data(), unsigned(json_text.size()), base_dir,
                                    tinygltf::REQUIRE_VERSION);
  }
  // tinygltf reports several lines; InputError makes them one.
  if (!ok) throw InputError(source.file, "tinygltf: " + (error.empty() ? warning : error));
  loaded.encoded_images.resize(loaded.model.images.size());

  // Data URIs are decoded by tinygltf; their length is only known now.
  for (std::size_t i = 0; i < loaded.model.buffers.size(); ++i) {
    const auto& buffer = loaded.model.buffers[i];
    const auto& view_lengths = loaded.model.bufferViews;
    for (std::size_t v = 0; v < view_lengths.size(); ++v) {
      const auto& view = view_lengths[v];
      if (view.buffer == int(i) && view.byteOffset + view.byteLength > buffer.data.size())
        fail_at(source.file, fmt::format("/bufferViews/{}", v),
                fmt::format("buffer view ends at byte {}, but buffer {} holds only {} bytes", view.byteOffset + view.byteLength, i,
                            buffer.data.size()));
    }
  }
  return loaded;
}

}  // namespace specula::scene::detail
