#pragma once
// What recording needs of one draw item, resolved before anything is recorded: its buffers and
// index range, its material's bind group, its probe's lookup group, its face culling. The prepare
// stage fills one per FrameData::draws entry (the lookup group once the probes stage has made the
// probe's textures); queued draw commands point at them, so the record stage looks nothing up.
#include <glm/glm.hpp>

#include <cstdint>

#include "frame/face_culling.h"
#include "gpu/bind_group.h"
#include "gpu/buffer.h"
#include "render/gpu_assets.h"
#include "render/shader_variant.h"

namespace specula::render {

struct PreparedDraw {
  const gpu::Buffer* vertices = nullptr;
  const gpu::Buffer* indices = nullptr;
  const GpuPrimitive* primitive = nullptr;
  const gpu::BindGroup* material = nullptr;
  uint32_t material_id = 0;         // the sort key's material field
  const gpu::BindGroup* lookup = nullptr;  // mirrors: the probe's (or the environment's) lookup group
  const gpu::BindGroup* blend_lookup = nullptr;  // mirrors: the blended second probe's, or one with no probe (mode.x 0)
  frame::FaceCulling culling;
  ShaderVariant variant;            // of its surface pipelines, in every pass of this frame
  bool mirror = false;              // drawn with the reflective pipeline in the camera's view
};

}  // namespace specula::render
