#pragma once
// The scene file's "settings": {"textures": ...} (docs/scene-format.md): whether the glTF textures
// a scene samples are block-compressed at load, and how (docs/compression.md, "In the engine").
// Plain values: engine/render maps them onto engine/compress's formats.
namespace specula::scene {

// None: uploaded as RGBA8. Auto: per texture the smallest format that meets psnr_db. The others:
// that format for every texture it can store.
enum class TextureCompression { None, Auto, Bc1, Bc3, Bc4, Bc5, Bc7 };
enum class TextureQuality { Fast, Normal, Best };

struct TextureSettings {
  TextureCompression compression = TextureCompression::None;
  float psnr_db = 40.0f;  // auto's budget: PSNR against the uncompressed texture, every mip level pooled
  TextureQuality quality = TextureQuality::Normal;

  friend bool operator==(const TextureSettings&, const TextureSettings&) = default;
};

}  // namespace specula::scene
