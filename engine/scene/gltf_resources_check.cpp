#include "scene/gltf_resources_check.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "scene/gltf_json_fields.h"

namespace specula::scene::detail {
namespace {

// The GLB BIN chunk is padded to 4 bytes, so it may be up to 3 bytes longer than the buffer.
constexpr std::uint64_t kGlbChunkAlignment = 4;

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Returns the readable size of an external file, or fails naming the uri.
std::uint64_t readable_size(const JsonFields& f, const GltfSource& source, const std::string& uri, const std::string& pointer) {
  const std::filesystem::path path = source.base_dir / decode_uri(uri);
  std::ifstream in(path, std::ios::binary);
  if (!in) f.fail(pointer, fmt::format("cannot read '{}': {}", uri, std::strerror(errno)));
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) f.fail(pointer, fmt::format("cannot read '{}': {}", uri, error.message()));
  return size;
}

}  // namespace

bool is_data_uri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

std::string decode_uri(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex_value(uri[i + 1]) >= 0 && hex_value(uri[i + 2]) >= 0) {
      out += char(hex_value(uri[i + 1]) * 16 + hex_value(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

void check_gltf_resources(const nlohmann::json& document, const GltfSource& source) {
  const JsonFields f(source.file, document);
  if (const auto* buffers = JsonFields::find(document, "buffers")) {
    for (std::size_t i = 0; i < buffers->size(); ++i) {
      const auto& buffer = (*buffers)[i];
      const std::string p = child("/buffers", i);
      const auto length = buffer["byteLength"].get<std::uint64_t>();
      const auto* uri = JsonFields::find(buffer, "uri");
      if (!uri) {
        // Only the first buffer of a GLB may omit the uri: it is the BIN chunk.
        if (!source.is_glb || i != 0) f.fail(child(p, "uri"), "buffer has no uri (only the first buffer of a .glb may omit it)");
        if (!source.has_bin_chunk) f.fail(p, "refers to the GLB BIN chunk, but the file has none");
        if (length > source.bin_chunk_size || source.bin_chunk_size - length >= kGlbChunkAlignment)
          f.fail(child(p, "byteLength"), fmt::format("byteLength {} does not match the GLB BIN chunk of {} bytes", length, source.bin_chunk_size));
        continue;
      }
      const auto text = uri->get<std::string>();
      if (is_data_uri(text)) continue;  // decoded and size-checked after tinygltf loads it
      const auto size = readable_size(f, source, text, child(p, "uri"));
      if (size < length) f.fail(child(p, "byteLength"), fmt::format("'{}' has {} bytes, fewer than byteLength {}", text, size, length));
    }
  }
  if (const auto* images = JsonFields::find(document, "images")) {
    for (std::size_t i = 0; i < images->size(); ++i) {
      const auto* uri = JsonFields::find((*images)[i], "uri");
      if (!uri || is_data_uri(uri->get<std::string>())) continue;
      readable_size(f, source, uri->get<std::string>(), child(child("/images", i), "uri"));
    }
  }
}

}  // namespace specula::scene::detail
