#include "render/material_cache.h"

#include <cstring>
#include <string>

#include "render/shader_variant.h"


namespace specula::render {

using namespace specula::gpu;

MaterialCache::MaterialCache(const Device& device, Queue& queue, BindGroupLayout layout)
    : device_(device), queue_(queue), layout_(std::move(layout)) {}

const GpuMaterial& MaterialCache::get(const frame::DrawItem& item, GpuAssets& assets) {
  const scene::Material& m = item.material;
  const MaterialTextures present{.base_color = m.base_color_texture.present(), .emissive = m.emissive_texture.present(),
                                 .metallic_roughness = m.metallic_roughness_texture.present(),
                                 .occlusion = m.occlusion_texture.present(), .normal = m.normal_texture.present()};
  const bool textured = present.base_color || present.emissive || present.metallic_roughness || present.occlusion || present.normal;
  const MaterialUniforms u = pack_material_uniforms(m, item.reflective, present);
  // The key: the uniform bytes, plus which textures (asset and glTF texture indices) when textured.
  Key key{};
  std::memcpy(key.data(), &u, sizeof(u));
  const int texture = present.base_color ? m.base_color_texture.texture : -1;
  const int emissive_texture = present.emissive ? m.emissive_texture.texture : -1;
  const int metallic_roughness_texture = present.metallic_roughness ? m.metallic_roughness_texture.texture : -1;
  const int occlusion_texture = present.occlusion ? m.occlusion_texture.texture : -1;
  const int normal_texture = present.normal ? m.normal_texture.texture : -1;
  if (textured) {
    const void* asset = item.asset.get();
    std::byte* at = key.data() + sizeof(u);
    std::memcpy(at, &asset, sizeof(asset));
    at += sizeof(asset);
    for (const int index : {texture, emissive_texture, metallic_roughness_texture, occlusion_texture, normal_texture}) {
      std::memcpy(at, &index, sizeof(index));
      at += sizeof(index);
    }
  }
  if (auto it = materials_.find(key); it != materials_.end()) return it->second;

  const std::string label = m.name.empty() ? "material " + std::to_string(materials_.size()) : m.name;
  Buffer buffer = device_.create_buffer({.label = label + " uniforms", .size = sizeof(u),
                                         .usage = BufferUsage::Uniform | BufferUsage::CopyDst});
  queue_.write_buffer(buffer, 0, std::as_bytes(std::span(&u, 1)));
  // A glTF texture's view and sampler, or white through the default sampler.
  auto bound = [&](int gltf_texture) -> std::pair<TextureView, Sampler> {
    if (gltf_texture < 0) return {assets.white(), assets.sampler(scene::Sampler{})};
    return {assets.texture_view(item.asset, gltf_texture), assets.sampler(item.asset->textures[size_t(gltf_texture)].sampler)};
  };
  const auto [view, sampler] = bound(texture);
  const auto [emissive_view, emissive_sampler] = bound(emissive_texture);
  const auto [metallic_roughness_view, metallic_roughness_sampler] = bound(metallic_roughness_texture);
  const auto [occlusion_view, occlusion_sampler] = bound(occlusion_texture);
  const auto [normal_view, normal_sampler] = bound(normal_texture);
  BindGroup group = device_.create_bind_group({.label = label, .layout = layout_,
                                               .entries = {{0, BufferBinding{buffer}}, {1, view}, {2, sampler},
                                                           {3, emissive_view}, {4, emissive_sampler},
                                                           {5, metallic_roughness_view}, {6, metallic_roughness_sampler},
                                                           {7, occlusion_view}, {8, occlusion_sampler},
                                                           {9, normal_view}, {10, normal_sampler}}});
  const GpuMaterial& made =
      materials_
          .emplace(key, GpuMaterial{.id = uint32_t(materials_.size()), .bind_group = group, .uniforms = u,
                                    .asset = textured ? item.asset.get() : nullptr, .texture = texture,
                                    .emissive_texture = emissive_texture,
                                    .metallic_roughness_texture = metallic_roughness_texture,
                                    .occlusion_texture = occlusion_texture, .normal_texture = normal_texture,
                                    .features = material_features(u)})
          .first->second;
  by_id_.push_back(&made);
  return made;
}

}  // namespace specula::render
