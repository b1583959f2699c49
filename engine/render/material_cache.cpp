#include "render/material_cache.h"

#include <cstring>
#include <string>


namespace specula::render {

using namespace specula::gpu;

MaterialCache::MaterialCache(const Device& device, Queue& queue, BindGroupLayout layout)
    : device_(device), queue_(queue), layout_(std::move(layout)) {}

const GpuMaterial& MaterialCache::get(const frame::DrawItem& item, GpuAssets& assets) {
  const scene::Material& m = item.material;
  const bool textured = m.base_color_texture.present();
  const MaterialUniforms u = pack_material_uniforms(m, item.reflective, textured);
  // The key: the uniform bytes, plus which texture (asset and glTF texture index) when textured.
  Key key{};
  std::memcpy(key.data(), &u, sizeof(u));
  if (textured) {
    const void* asset = item.asset.get();
    const int texture = m.base_color_texture.texture;
    std::memcpy(key.data() + sizeof(u), &asset, sizeof(asset));
    std::memcpy(key.data() + sizeof(u) + sizeof(asset), &texture, sizeof(texture));
  }
  if (auto it = materials_.find(key); it != materials_.end()) return it->second;

  const std::string label = m.name.empty() ? "material " + std::to_string(materials_.size()) : m.name;
  Buffer buffer = device_.create_buffer({.label = label + " uniforms", .size = sizeof(u),
                                         .usage = BufferUsage::Uniform | BufferUsage::CopyDst});
  queue_.write_buffer(buffer, 0, std::as_bytes(std::span(&u, 1)));
  TextureView view = assets.white();
  Sampler sampler;
  if (textured) {
    view = assets.texture_view(item.asset, m.base_color_texture.texture);
    sampler = assets.sampler(item.asset->textures[size_t(m.base_color_texture.texture)].sampler);
  } else {
    sampler = assets.sampler(scene::Sampler{});
  }
  BindGroup group = device_.create_bind_group(
      {.label = label, .layout = layout_, .entries = {{0, BufferBinding{buffer}}, {1, view}, {2, sampler}}});
  const GpuMaterial& made =
      materials_
          .emplace(key, GpuMaterial{.id = uint32_t(materials_.size()), .bind_group = group, .uniforms = u,
                                    .asset = textured ? item.asset.get() : nullptr,
                                    .texture = textured ? m.base_color_texture.texture : -1})
          .first->second;
  by_id_.push_back(&made);
  return made;
}

}  // namespace specula::render
