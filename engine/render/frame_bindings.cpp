#include "render/frame_bindings.h"

#include <glm/gtc/packing.hpp>

#include "frame/projector_math.h"
#include "render/frame_uniforms.h"

namespace specula::render {

using namespace specula::gpu;

FrameBindings::FrameBindings(const Device& device, Queue& queue, BindGroupLayout layout)
    : device_(device), queue_(queue), layout_(std::move(layout)),
      camera_uniforms_(device.create_buffer({.label = "forward frame uniforms", .size = sizeof(FrameUniforms),
                                             .usage = BufferUsage::Uniform | BufferUsage::CopyDst})),
      no_environment_(black_environment(device, queue)),
      projector_sampler_(device.create_sampler({.label = "projector sampler", .address_mode_u = AddressMode::ClampToBorder,
                                                .address_mode_v = AddressMode::ClampToBorder,
                                                .mag_filter = FilterMode::Linear, .min_filter = FilterMode::Linear,
                                                .border_color = BorderColor::TransparentBlack})) {}

const EnvironmentTexture& FrameBindings::environment_texture(const frame::FrameData& frame) {
  if (!frame.environment) return no_environment_;
  const std::pair<std::string, int> key{frame.environment->image_path.string(), int(frame.environment->mapping)};
  auto it = environments_.find(key);
  if (it == environments_.end())
    it = environments_.emplace(key, load_environment_texture(device_, queue_, frame.environment->image_path,
                                                             frame.environment->mapping)).first;
  return it->second;
}

BindGroup FrameBindings::make_group(const frame::FrameData& frame, const Buffer& uniforms, const std::string& label) {
  const EnvironmentTexture& env = environment_texture(frame);
  std::vector<BindGroupEntry> entries = {{0, BufferBinding{uniforms}}, {1, env.view}, {2, env.sampler}};
  for (uint32_t i = 0; i < kMaxProjectors; ++i)
    entries.push_back({3 + i, i < frame.projectors.size() ? projector_texture(frame.projectors[i].projector.texture_path)
                                                          : no_environment_.view});
  entries.push_back({7, projector_sampler_});
  return device_.create_bind_group({.label = label, .layout = layout_, .entries = std::move(entries)});
}

void FrameBindings::prepare(const frame::FrameData& frame, const std::string& where) {
  const FrameUniforms u = pack_frame_uniforms(frame, where);
  queue_.write_buffer(camera_uniforms_, 0, std::as_bytes(std::span(&u, 1)));
  std::optional<std::pair<std::string, int>> env_key;
  if (frame.environment) env_key = std::pair{frame.environment->image_path.string(), int(frame.environment->mapping)};
  std::vector<std::string> projector_keys;
  for (const frame::ProjectorData& p : frame.projectors) projector_keys.push_back(p.projector.texture_path.string());
  if (camera_group_ && env_key == bound_environment_ && projector_keys == bound_projectors_) return;
  camera_group_ = make_group(frame, camera_uniforms_, "forward frame");
  ++generation_;
  bound_environment_ = env_key;
  bound_projectors_ = std::move(projector_keys);
}

const TextureView& FrameBindings::projector_texture(const std::filesystem::path& path) {
  auto it = projector_textures_.find(path.string());
  if (it != projector_textures_.end()) return it->second;
  const frame::ProjectorTexture image = frame::load_projector_texture(path);
  std::vector<uint16_t> halfs(image.texels.size() * 4);
  for (size_t i = 0; i < image.texels.size(); ++i)
    for (int c = 0; c < 4; ++c) halfs[i * 4 + c] = glm::packHalf1x16(image.texels[i][c]);
  Texture t = device_.create_texture({.label = "projector " + path.filename().string(),
                                      .size = {uint32_t(image.width), uint32_t(image.height)},
                                      .format = TextureFormat::RGBA16Float,
                                      .usage = TextureUsage::TextureBinding | TextureUsage::CopyDst});
  queue_.write_texture({.texture = t}, std::as_bytes(std::span(halfs)), {}, {uint32_t(image.width), uint32_t(image.height), 1});
  return projector_textures_.emplace(path.string(), t.create_view()).first->second;
}

}  // namespace specula::render
