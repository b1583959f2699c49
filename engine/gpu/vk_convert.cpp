#include "gpu/vk_convert.h"

namespace specula::gpu {

uint32_t vertex_format_size(VertexFormat format) {
  switch (format) {
    case VertexFormat::Uint8x4: case VertexFormat::Unorm8x4: case VertexFormat::Uint32: case VertexFormat::Float32:
    case VertexFormat::Float16x2: return 4;
    case VertexFormat::Uint32x2: case VertexFormat::Float32x2: case VertexFormat::Float16x4: return 8;
    case VertexFormat::Float32x3: return 12;
    case VertexFormat::Uint32x4: case VertexFormat::Float32x4: return 16;
  }
  return 0;
}

}  // namespace specula::gpu

namespace specula::gpu::detail {

VkBufferUsageFlags to_vk(BufferUsage u) {
  VkBufferUsageFlags f = 0;
  if (has(u, BufferUsage::CopySrc) || has(u, BufferUsage::MapWrite)) f |= VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  if (has(u, BufferUsage::CopyDst) || has(u, BufferUsage::MapRead)) f |= VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  if (has(u, BufferUsage::Index)) f |= VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
  if (has(u, BufferUsage::Vertex)) f |= VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
  if (has(u, BufferUsage::Uniform)) f |= VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
  if (has(u, BufferUsage::Storage)) f |= VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  if (has(u, BufferUsage::Indirect)) f |= VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT;
  if (has(u, BufferUsage::QueryResolve)) f |= VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  return f;
}

VkImageUsageFlags to_vk(TextureUsage u, bool depth) {
  VkImageUsageFlags f = 0;
  if (has(u, TextureUsage::CopySrc)) f |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if (has(u, TextureUsage::CopyDst)) f |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (has(u, TextureUsage::TextureBinding)) f |= VK_IMAGE_USAGE_SAMPLED_BIT;
  if (has(u, TextureUsage::StorageBinding)) f |= VK_IMAGE_USAGE_STORAGE_BIT;
  if (has(u, TextureUsage::RenderAttachment))
    f |= depth ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  return f;
}

VkShaderStageFlags to_vk(ShaderStage s) {
  VkShaderStageFlags f = 0;
  if (has(s, ShaderStage::Vertex)) f |= VK_SHADER_STAGE_VERTEX_BIT;
  if (has(s, ShaderStage::Fragment)) f |= VK_SHADER_STAGE_FRAGMENT_BIT;
  if (has(s, ShaderStage::Compute)) f |= VK_SHADER_STAGE_COMPUTE_BIT;
  return f;
}

VkSamplerAddressMode to_vk(AddressMode m) {
  switch (m) {
    case AddressMode::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case AddressMode::Repeat: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case AddressMode::MirrorRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case AddressMode::ClampToBorder: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  }
  return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
}

VkFilter to_vk(FilterMode m) { return m == FilterMode::Linear ? VK_FILTER_LINEAR : VK_FILTER_NEAREST; }
VkSamplerMipmapMode to_vk_mipmap(FilterMode m) {
  return m == FilterMode::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
}

VkCompareOp to_vk(CompareFunction c) {
  switch (c) {
    case CompareFunction::Undefined: case CompareFunction::Always: return VK_COMPARE_OP_ALWAYS;
    case CompareFunction::Never: return VK_COMPARE_OP_NEVER;
    case CompareFunction::Less: return VK_COMPARE_OP_LESS;
    case CompareFunction::Equal: return VK_COMPARE_OP_EQUAL;
    case CompareFunction::LessEqual: return VK_COMPARE_OP_LESS_OR_EQUAL;
    case CompareFunction::Greater: return VK_COMPARE_OP_GREATER;
    case CompareFunction::NotEqual: return VK_COMPARE_OP_NOT_EQUAL;
    case CompareFunction::GreaterEqual: return VK_COMPARE_OP_GREATER_OR_EQUAL;
  }
  return VK_COMPARE_OP_ALWAYS;
}

VkPrimitiveTopology to_vk(PrimitiveTopology t) {
  switch (t) {
    case PrimitiveTopology::PointList: return VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    case PrimitiveTopology::LineList: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    case PrimitiveTopology::LineStrip: return VK_PRIMITIVE_TOPOLOGY_LINE_STRIP;
    case PrimitiveTopology::TriangleList: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    case PrimitiveTopology::TriangleStrip: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
  }
  return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
}

VkCullModeFlags to_vk(CullMode m) {
  switch (m) {
    case CullMode::None: return VK_CULL_MODE_NONE;
    case CullMode::Front: return VK_CULL_MODE_FRONT_BIT;
    case CullMode::Back: return VK_CULL_MODE_BACK_BIT;
  }
  return VK_CULL_MODE_NONE;
}

VkFormat to_vk(VertexFormat f) {
  switch (f) {
    case VertexFormat::Uint8x4: return VK_FORMAT_R8G8B8A8_UINT;
    case VertexFormat::Unorm8x4: return VK_FORMAT_R8G8B8A8_UNORM;
    case VertexFormat::Uint32: return VK_FORMAT_R32_UINT;
    case VertexFormat::Uint32x2: return VK_FORMAT_R32G32_UINT;
    case VertexFormat::Uint32x4: return VK_FORMAT_R32G32B32A32_UINT;
    case VertexFormat::Float32: return VK_FORMAT_R32_SFLOAT;
    case VertexFormat::Float32x2: return VK_FORMAT_R32G32_SFLOAT;
    case VertexFormat::Float32x3: return VK_FORMAT_R32G32B32_SFLOAT;
    case VertexFormat::Float32x4: return VK_FORMAT_R32G32B32A32_SFLOAT;
    case VertexFormat::Float16x2: return VK_FORMAT_R16G16_SFLOAT;
    case VertexFormat::Float16x4: return VK_FORMAT_R16G16B16A16_SFLOAT;
  }
  return VK_FORMAT_UNDEFINED;
}

VkBlendFactor to_vk(BlendFactor f) {
  switch (f) {
    case BlendFactor::Zero: return VK_BLEND_FACTOR_ZERO;
    case BlendFactor::One: return VK_BLEND_FACTOR_ONE;
    case BlendFactor::Src: return VK_BLEND_FACTOR_SRC_COLOR;
    case BlendFactor::OneMinusSrc: return VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR;
    case BlendFactor::SrcAlpha: return VK_BLEND_FACTOR_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha: return VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    case BlendFactor::Dst: return VK_BLEND_FACTOR_DST_COLOR;
    case BlendFactor::OneMinusDst: return VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR;
    case BlendFactor::DstAlpha: return VK_BLEND_FACTOR_DST_ALPHA;
    case BlendFactor::OneMinusDstAlpha: return VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA;
  }
  return VK_BLEND_FACTOR_ONE;
}

VkBlendOp to_vk(BlendOperation op) {
  switch (op) {
    case BlendOperation::Add: return VK_BLEND_OP_ADD;
    case BlendOperation::Subtract: return VK_BLEND_OP_SUBTRACT;
    case BlendOperation::ReverseSubtract: return VK_BLEND_OP_REVERSE_SUBTRACT;
    case BlendOperation::Min: return VK_BLEND_OP_MIN;
    case BlendOperation::Max: return VK_BLEND_OP_MAX;
  }
  return VK_BLEND_OP_ADD;
}

VkImageViewType to_vk(TextureViewDimension d) {
  switch (d) {
    case TextureViewDimension::D1: return VK_IMAGE_VIEW_TYPE_1D;
    case TextureViewDimension::D2: return VK_IMAGE_VIEW_TYPE_2D;
    case TextureViewDimension::D2Array: return VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    case TextureViewDimension::Cube: return VK_IMAGE_VIEW_TYPE_CUBE;
    case TextureViewDimension::CubeArray: return VK_IMAGE_VIEW_TYPE_CUBE_ARRAY;
    case TextureViewDimension::D3: return VK_IMAGE_VIEW_TYPE_3D;
    case TextureViewDimension::Undefined: break;
  }
  return VK_IMAGE_VIEW_TYPE_2D;
}

VkDescriptorType to_vk_descriptor(const BindingType& type) {
  if (auto* b = std::get_if<BufferBindingLayout>(&type)) {
    const bool uniform = b->type == BufferBindingType::Uniform;
    if (b->has_dynamic_offset)
      return uniform ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC;
    return uniform ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  }
  if (std::holds_alternative<SamplerBindingLayout>(type)) return VK_DESCRIPTOR_TYPE_SAMPLER;
  if (std::holds_alternative<TextureBindingLayout>(type)) return VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE;
  return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
}

}  // namespace specula::gpu::detail
