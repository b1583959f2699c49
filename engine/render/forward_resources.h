#pragma once
// The forward renderer's GPU state (private to engine/render): pipelines, caches, the frame's
// bind groups and every probe's textures. forward_renderer.cpp draws the camera's view;
// forward_probes.cpp updates probes with the same recording code.
#include <glm/glm.hpp>

#include <cstddef>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "frame/probe_schedule.h"
#include "gpu/command_encoder.h"
#include "gpu/render_pass.h"
#include "render/environment_texture.h"
#include "render/forward_renderer.h"
#include "render/frame_uniforms.h"
#include "render/gpu_assets.h"
#include "render/material_cache.h"
#include "render/probe_conversion.h"
#include "render/prepared_draw.h"
#include "render/probe_mips.h"
#include "render/surface_pipelines.h"

namespace specula::render {

// Push constants of every forward pipeline (shaders/forward/object.glsl).
struct ObjectPush {
  glm::mat4 model{1.0f};
  glm::ivec4 view{0};  // x: first view of the pass, y: paraboloid layer
};

// The vertex buffer layout of ForwardVertex, as shaders/forward/mesh.vert reads it.
inline gpu::VertexBufferLayout forward_vertex_layout() {
  return {.array_stride = sizeof(ForwardVertex),
          .attributes = {{gpu::VertexFormat::Float32x3, offsetof(ForwardVertex, position), 0},
                         {gpu::VertexFormat::Float32x3, offsetof(ForwardVertex, normal), 1},
                         {gpu::VertexFormat::Float32x2, offsetof(ForwardVertex, uv), 2}}};
}

// One probe's textures and bookkeeping, kept across frames while its mapping and size stay.
struct ProbeResources {
  envmap::Mapping mapping = envmap::Mapping::Cube;
  int size = 0;
  bool direct = false;      // dual-paraboloid rendered directly (two warped passes), no cube
  gpu::Texture cube;        // the rendered faces (absent when direct)
  gpu::Texture map;         // what surfaces read: the cube itself, or the converted/direct map
  gpu::Texture depth;       // one layer per face (or paraboloid half)
  gpu::Buffer frame_buffer; // the probe passes' views
  gpu::Buffer lookup_buffer;
  gpu::BindGroup lookup_group;
  frame::ProbeUpdateState schedule;
  std::optional<glm::mat3> converted_for_view;  // hemispherical: camera rotation of the last conversion
  uint64_t memory_bytes = 0;
};

struct ForwardRenderer::Resources {
  const gpu::Device& device;
  gpu::Queue& queue;
  gpu::BindGroupLayout frame_layout, material_layout, probe_layout;
  gpu::PipelineLayout surface_layout, reflective_layout, background_layout;
  std::optional<SurfacePipelines> lit, reflective;
  gpu::RenderPipeline background;
  // Probe passes (linear RGBA16F targets), made on the first probe update only.
  struct ProbePipelines {
    struct Pair {
      SurfacePipelines lit;
      gpu::RenderPipeline background;
    };
    // Each kind is compiled on first use. Cube faces and the front paraboloid half are mirror
    // images of a camera's view (a cube map is left-handed), so their front faces wind clockwise.
    std::optional<Pair> face;             // one face per pass
    std::optional<Pair> multiview;        // six faces in one pass
    std::optional<Pair> paraboloid[2];    // direct dual-paraboloid halves (front, back)
    ProbeConverter converter;
    ProbeMipBuilder mips;
  };
  std::optional<ProbePipelines> probe_pipelines;
  gpu::Buffer frame_buffer;
  GpuAssets assets;
  MaterialCache materials;
  std::map<std::pair<std::string, int>, EnvironmentTexture> environments;  // by path and mapping
  EnvironmentTexture no_environment;
  std::optional<std::pair<std::string, int>> bound_environment;
  std::map<std::string, gpu::TextureView> projector_textures;  // by path, linear RGBA16F
  std::vector<std::string> bound_projectors;                    // texture paths of the bound slots
  gpu::Sampler projector_sampler;                               // bilinear, clamp-to-border black
  gpu::Sampler probe_sampler, probe_wrap_sampler;               // trilinear; wrap_s for lat-long maps
  gpu::Texture empty_cube, empty_layers;                        // bound where a probe has no such view
  gpu::BindGroup frame_group, environment_lookup_group;
  gpu::Texture color, depth;
  std::vector<PreparedDraw> prepared;  // one per FrameData::draws entry, reused across frames
  std::vector<DrawCommand> commands;   // the camera's queued draws, reused across frames
  std::vector<bool> probes_used;       // per FrameData::probes: read by a mirror the camera sees
  std::map<std::string, ProbeResources> probes;  // by probe name

  Resources(const gpu::Device& d, gpu::Queue& q);
  const gpu::TextureView& projector_texture(const std::filesystem::path& path);
  const EnvironmentTexture& environment_texture(const frame::FrameData& frame);
  // Frame group entries 1..7 (environment and projectors) for the frame, with `uniforms` at 0.
  gpu::BindGroup make_frame_group(const frame::FrameData& frame, const gpu::Buffer& uniforms, const std::string& label);

  void prepare_targets(uint32_t width, uint32_t height);
  void prepare_frame_group(const frame::FrameData& frame, const std::string& where);
  // The stages of ForwardRenderer::render, in order.
  void prepare(const frame::FrameData& frame, const RenderOptions& options);
  void queue_camera(const frame::FrameData& frame, const RenderOptions& options, FrameStats& stats);
  void resolve_lookups(const frame::FrameData& frame);
  // Walks `list` binding only what changed; counts draws and triangles into stats.
  void record(gpu::RenderPass& pass, const frame::FrameData& frame, const std::vector<DrawCommand>& list,
              const gpu::BindGroup& group, glm::ivec4 view, FrameStats& stats);
  const gpu::BindGroup& lookup_group_of(const frame::FrameData& frame, const frame::DrawItem& item);

  // forward_probes.cpp: records the updates the schedule asks for, before the main pass.
  std::vector<ProbeReport> update_probes(gpu::CommandEncoder& encoder, const frame::FrameData& frame,
                                         const RenderOptions& options, const std::string& where);
  enum class ProbePassKind { Face, Multiview, ParaboloidFront, ParaboloidBack };
  ProbePipelines::Pair& probe_pipeline(ProbePassKind kind);
  // The probe's resources, made (and their render targets cleared through `encoder`) when it is
  // first used or its mapping, size or method changed.
  ProbeResources& probe_resources(gpu::CommandEncoder& encoder, const frame::ProbeData& probe, const RenderOptions& options);
};

}  // namespace specula::render
