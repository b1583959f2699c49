#pragma once
// One bind group per distinct resolved material (factors after overrides, base-colour, emissive and
// metallic-roughness, occlusion and normal textures and their samplers): draws that look the same share a bind, so sorting by material id saves binds. Ids
// are dense, in first-use order, and go into the sort key's material field.
#include <array>
#include <cstddef>
#include <map>
#include <vector>

#include "frame/frame_data.h"
#include "gpu/device.h"
#include "render/frame_uniforms.h"
#include "render/gpu_assets.h"

namespace specula::render {

struct GpuMaterial {
  uint32_t id = 0;
  gpu::BindGroup bind_group;
  // What the bind group holds, for batched passes that keep every material in one buffer
  // (batch_buffers.h): the uniforms, and the glTF textures (-1: none).
  MaterialUniforms uniforms;
  const scene::ImportedScene* asset = nullptr;
  int texture = -1;
  int emissive_texture = -1;
  int metallic_roughness_texture = -1;
  int occlusion_texture = -1;
  int normal_texture = -1;
  uint32_t features = 0;  // what its shader variant compiles in (shader_variant.h's MaterialFeature bits)
};

class MaterialCache {
 public:
  MaterialCache(const gpu::Device& device, gpu::Queue& queue, gpu::BindGroupLayout layout);

  const GpuMaterial& get(const frame::DrawItem& item, GpuAssets& assets);
  std::size_t size() const { return materials_.size(); }
  // The material of id `id` (< size()).
  const GpuMaterial& at(uint32_t id) const { return *by_id_[id]; }

 private:
  const gpu::Device& device_;
  gpu::Queue& queue_;
  gpu::BindGroupLayout layout_;
  // The bytes of what the bind group holds: the uniforms, then (textured) which asset and glTF
  // textures (base colour, emissive, metallic-roughness, occlusion, normal); fixed-size, so that looking an item's
  // material up allocates nothing.
  using Key = std::array<std::byte, sizeof(MaterialUniforms) + sizeof(const void*) + 5 * sizeof(int)>;
  std::map<Key, GpuMaterial> materials_;
  std::vector<const GpuMaterial*> by_id_;  // map nodes stay where they are
};

}  // namespace specula::render
