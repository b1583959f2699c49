#pragma once
// Set 0 of every forward pass: the frame uniforms with the environment texture and the projector
// textures beside them. The camera's frame group is remade only when the environment or the
// projectors change; a probe's passes get a group of their own over their views' uniforms.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frame/frame_data.h"
#include "gpu/device.h"
#include "gpu/queue.h"
#include "render/environment_texture.h"

namespace specula::render {

class FrameBindings {
 public:
  FrameBindings(const gpu::Device& device, gpu::Queue& queue, gpu::BindGroupLayout layout);

  // Writes the camera's frame uniforms; remakes its group when the environment or projectors
  // changed. Loads what is new (InputError names `where` for unreadable files).
  void prepare(const frame::FrameData& frame, const std::string& where);
  const gpu::BindGroup& camera_group() const { return camera_group_; }
  // Counts the camera group's remakes: a group from make_group is current while this is unchanged.
  uint64_t generation() const { return generation_; }
  // A group over other uniforms (a probe's views) with the frame's environment and projectors.
  gpu::BindGroup make_group(const frame::FrameData& frame, const gpu::Buffer& uniforms, const std::string& label);

 private:
  const gpu::TextureView& projector_texture(const std::filesystem::path& path);
  const EnvironmentTexture& environment_texture(const frame::FrameData& frame);

  const gpu::Device& device_;
  gpu::Queue& queue_;
  gpu::BindGroupLayout layout_;
  gpu::Buffer camera_uniforms_;
  gpu::BindGroup camera_group_;
  uint64_t generation_ = 0;
  std::map<std::pair<std::string, int>, EnvironmentTexture> environments_;  // by path and mapping
  EnvironmentTexture no_environment_;
  std::optional<std::pair<std::string, int>> bound_environment_;
  std::map<std::string, gpu::TextureView> projector_textures_;  // by path, linear RGBA16F
  std::vector<std::string> bound_projectors_;                    // texture paths of the bound slots
  gpu::Sampler projector_sampler_;                               // bilinear, clamp-to-border black
};

}  // namespace specula::render
