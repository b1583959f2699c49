// libFuzzer target: images as glTF carries them (PNG or JPEG bytes in a .glb's BIN chunk), through
// the importer's OpenImageIO decoding, mip generation and colour conversion.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/gltf_import.h"

namespace {

void append_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int k = 0; k < 4; ++k) out.push_back(uint8_t(v >> (8 * k)));
}

// A .glb whose only image is `image`, bound as a base-colour texture.
std::vector<uint8_t> glb_with_image(std::span<const uint8_t> image) {
  const uint32_t length = uint32_t(image.size());
  std::string json = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)" + std::to_string(length) +
                     R"(}],"bufferViews":[{"buffer":0,"byteLength":)" + std::to_string(length) +
                     R"(}],"images":[{"bufferView":0,"mimeType":"image/png"}],"textures":[{"source":0}],)"
                     R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}]})";
  while (json.size() % 4) json += ' ';
  const uint32_t bin_padded = (length + 3) / 4 * 4;
  std::vector<uint8_t> out;
  append_u32(out, 0x46546C67);  // "glTF"
  append_u32(out, 2);
  append_u32(out, uint32_t(12 + 8 + json.size() + 8 + bin_padded));
  append_u32(out, uint32_t(json.size()));
  append_u32(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  append_u32(out, bin_padded);
  append_u32(out, 0x004E4942);  // "BIN\0"
  out.insert(out.end(), image.begin(), image.end());
  out.resize(out.size() + (bin_padded - length), 0);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;  // a buffer needs byteLength >= 1
  const std::vector<uint8_t> glb = glb_with_image(std::span(data, size));
  try {
    specula::scene::import_gltf_bytes(glb, "fuzz.glb", "/nonexistent/fuzz");
  } catch (const specula::InputError&) {
  }
  return 0;
}
