#pragma once
// Multiview emulation for drivers whose multiview is broken. lavapipe (Mesa 22.3) draws every
// view of a multiview pass into layer 0 unless the vertex shader writes gl_Layer, which Vulkan
// forbids together with multiview (VUID-VkGraphicsPipelineCreateInfo-renderPass-06059). The
// first multiview pipeline of a device probes this by rendering two views into a two-layer 1x1
// target. If view 1 does not reach layer 1, every multiview pipeline is built once per view
// with viewMask 0 and the specialization constants of shaders/common/multiview.glsl (200: true,
// 201: the view), and each multiview pass is replayed once per view into single-layer views.
// Results are the same as native multiview; only the cost differs (one replay per view).
#include <vulkan/vulkan.h>

#include <array>
#include <vector>

#include "gpu/command_encoder.h"
#include "gpu/pipeline.h"

namespace specula::gpu {
class Device;
}

namespace specula::gpu::detail {

inline constexpr uint32_t kSpecMultiviewEmulated = 200;
inline constexpr uint32_t kSpecEmulatedViewIndex = 201;

// True if the device renders view i of a multiview pass into layer i (probed once per device).
bool multiview_is_native(const Device& device);

// Specialization data of one stage: shaders/common/multiview.glsl's two constants, then the
// pipeline's own for that stage (pipeline.h); keep it alive while the info is used.
struct StageSpecialization {
  std::vector<uint32_t> values;  // one 32-bit word per constant (VkBool32, int, uint or float bits)
  std::vector<VkSpecializationMapEntry> entries;
  VkSpecializationInfo info{};
  StageSpecialization(bool emulated, uint32_t view, const std::vector<SpecializationConstant>& constants);
  StageSpecialization(const StageSpecialization&) = delete;
};

// For every view bit in `mask`, a single-layer image view of each attachment at that layer
// (colour attachments in order, then depth); owned by the encoder.
std::vector<std::vector<VkImageView>> create_layer_views(EncoderState& encoder, const RenderPassDescriptor& desc,
                                                         uint32_t mask);

}  // namespace specula::gpu::detail
