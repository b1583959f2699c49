#include "render/forward_renderer.h"

#include <glm/gtc/packing.hpp>

#include <chrono>
#include <filesystem>

#include "frame/frustum.h"
#include "frame/projector_math.h"
#include "render/forward_resources.h"
#include "render/probe_lookup.h"

namespace specula::render {
namespace {

using namespace specula::gpu;
using Clock = std::chrono::steady_clock;

constexpr TextureFormat kColorFormat = TextureFormat::RGBA8UnormSrgb;
constexpr TextureFormat kDepthFormat = TextureFormat::Depth32Float;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

Texture empty_texture(const Device& device, const char* label, uint32_t layers) {
  return device.create_texture({.label = label, .size = {1, 1, layers}, .format = TextureFormat::RGBA16Float,
                                .usage = TextureUsage::TextureBinding | TextureUsage::CopyDst});
}

}  // namespace

ForwardRenderer::Resources::Resources(const Device& d, Queue& q)
    : device(d), queue(q),
      frame_layout(d.create_bind_group_layout(
          {.label = "forward frame",
           .entries = {{0, ShaderStage::Vertex | ShaderStage::Fragment,
                        BufferBindingLayout{.min_binding_size = sizeof(FrameUniforms)}},
                       {1, ShaderStage::Fragment, TextureBindingLayout{}},
                       {2, ShaderStage::Fragment, SamplerBindingLayout{}},
                       {3, ShaderStage::Fragment, TextureBindingLayout{}},
                       {4, ShaderStage::Fragment, TextureBindingLayout{}},
                       {5, ShaderStage::Fragment, TextureBindingLayout{}},
                       {6, ShaderStage::Fragment, TextureBindingLayout{}},
                       {7, ShaderStage::Fragment, SamplerBindingLayout{}}}})),
      material_layout(d.create_bind_group_layout(
          {.label = "forward material",
           .entries = {{0, ShaderStage::Fragment, BufferBindingLayout{.min_binding_size = sizeof(MaterialUniforms)}},
                       {1, ShaderStage::Fragment, TextureBindingLayout{}},
                       {2, ShaderStage::Fragment, SamplerBindingLayout{}}}})),
      probe_layout(d.create_bind_group_layout(
          {.label = "forward probe lookup",
           .entries = {{0, ShaderStage::Fragment, BufferBindingLayout{.min_binding_size = sizeof(ProbeLookupUniforms)}},
                       {1, ShaderStage::Fragment, TextureBindingLayout{.view_dimension = TextureViewDimension::Cube}},
                       {2, ShaderStage::Fragment, TextureBindingLayout{.view_dimension = TextureViewDimension::D2Array}},
                       {3, ShaderStage::Fragment, SamplerBindingLayout{}}}})),
      assets(d, q), materials(d, q, material_layout), no_environment(black_environment(d, q)),
      projector_sampler(d.create_sampler({.label = "projector sampler", .address_mode_u = AddressMode::ClampToBorder,
                                          .address_mode_v = AddressMode::ClampToBorder,
                                          .mag_filter = FilterMode::Linear, .min_filter = FilterMode::Linear,
                                          .border_color = BorderColor::TransparentBlack})),
      probe_sampler(d.create_sampler({.label = "probe sampler", .mag_filter = FilterMode::Linear,
                                      .min_filter = FilterMode::Linear, .mipmap_filter = FilterMode::Linear})),
      probe_wrap_sampler(d.create_sampler({.label = "probe sampler (wraps in s)", .address_mode_u = AddressMode::Repeat,
                                           .mag_filter = FilterMode::Linear, .min_filter = FilterMode::Linear,
                                           .mipmap_filter = FilterMode::Linear})),
      empty_cube(empty_texture(d, "no cube probe", 6)), empty_layers(empty_texture(d, "no layered probe", 1)) {
  static_assert(kMaxProjectors == 4, "the frame layout has bindings 3..6 for projector textures");
  const PushConstantRange push{ShaderStage::Vertex, 0, sizeof(ObjectPush)};
  surface_layout = d.create_pipeline_layout(
      {.label = "forward surface", .bind_group_layouts = {frame_layout, material_layout}, .push_constant_ranges = {push}});
  reflective_layout = d.create_pipeline_layout({.label = "forward reflective",
                                                .bind_group_layouts = {frame_layout, material_layout, probe_layout},
                                                .push_constant_ranges = {push}});
  background_layout = d.create_pipeline_layout(
      {.label = "forward background", .bind_group_layouts = {frame_layout}, .push_constant_ranges = {push}});
  frame_buffer = d.create_buffer(
      {.label = "forward frame uniforms", .size = sizeof(FrameUniforms), .usage = BufferUsage::Uniform | BufferUsage::CopyDst});
  // Surfaces without a probe read the distant environment through the same bind group slot.
  Buffer lookup = d.create_buffer({.label = "environment lookup", .size = sizeof(ProbeLookupUniforms),
                                   .usage = BufferUsage::Uniform | BufferUsage::CopyDst});
  const ProbeLookupUniforms none{};
  q.write_buffer(lookup, 0, std::as_bytes(std::span(&none, 1)));
  environment_lookup_group = d.create_bind_group(
      {.label = "environment lookup", .layout = probe_layout,
       .entries = {{0, BufferBinding{lookup}}, {1, empty_cube.create_view({.dimension = TextureViewDimension::Cube})},
                   {2, empty_layers.create_view({.dimension = TextureViewDimension::D2Array})}, {3, probe_sampler}}});
}

ForwardRenderer::~ForwardRenderer() = default;

ForwardRenderer::ForwardRenderer(const Device& device, Queue& queue) : r_(std::make_unique<Resources>(device, queue)) {
  Resources& r = *r_;
  auto module = [&](ShaderStage stage, const char* path, std::vector<std::pair<std::string, std::string>> defines = {}) {
    return device.create_shader_module({.source = {.stage = stage, .path = path, .defines = std::move(defines)}});
  };
  const ShaderModule mesh_vs = module(ShaderStage::Vertex, "forward/mesh.vert");
  const VertexBufferLayout vertex_layout = forward_vertex_layout();
  auto surface = [&](std::string label, const PipelineLayout& layout, ShaderModule fragment) {
    return SurfacePipelines(
        [&device = r.device, label, layout, mesh_vs, vertex_layout, fragment](const PrimitiveState& primitive) {
          return device.create_render_pipeline(
              {.label = label, .layout = layout, .vertex = {.module = mesh_vs, .buffers = {vertex_layout}},
               .fragment = FragmentState{.module = fragment, .targets = {{.format = kColorFormat}}},
               .primitive = primitive,
               .depth_stencil = DepthStencilState{.format = kDepthFormat, .depth_compare = CompareFunction::Less}});
        },
        FrontFace::Ccw);
  };
  r.lit.emplace(surface("forward lit", r.surface_layout, module(ShaderStage::Fragment, "forward/lit.frag")));
  r.reflective.emplace(surface("forward reflective", r.reflective_layout,
                               module(ShaderStage::Fragment, "forward/lit.frag", {{"REFLECTIVE", "1"}})));
  r.background = device.create_render_pipeline(
      {.label = "forward background", .layout = r.background_layout,
       .vertex = {.module = module(ShaderStage::Vertex, "forward/sky.vert")},
       .fragment = FragmentState{.module = module(ShaderStage::Fragment, "forward/sky.frag"), .targets = {{.format = kColorFormat}}},
       .depth_stencil = DepthStencilState{.format = kDepthFormat, .depth_write_enabled = false,
                                          .depth_compare = CompareFunction::LessEqual}});
}

void ForwardRenderer::Resources::prepare_targets(uint32_t width, uint32_t height) {
  if (color && color.width() == width && color.height() == height) return;
  color = device.create_texture({.label = "forward colour", .size = {width, height}, .format = kColorFormat,
                                 .usage = TextureUsage::RenderAttachment | TextureUsage::CopySrc});
  depth = device.create_texture({.label = "forward depth", .size = {width, height}, .format = kDepthFormat,
                                 .usage = TextureUsage::RenderAttachment});
}

const EnvironmentTexture& ForwardRenderer::Resources::environment_texture(const frame::FrameData& frame) {
  if (!frame.environment) return no_environment;
  const std::pair<std::string, int> key{frame.environment->image_path.string(), int(frame.environment->mapping)};
  auto it = environments.find(key);
  if (it == environments.end())
    it = environments.emplace(key, load_environment_texture(device, queue, frame.environment->image_path,
                                                            frame.environment->mapping)).first;
  return it->second;
}

BindGroup ForwardRenderer::Resources::make_frame_group(const frame::FrameData& frame, const Buffer& uniforms, const std::string& label) {
  const EnvironmentTexture& env = environment_texture(frame);
  std::vector<BindGroupEntry> entries = {{0, BufferBinding{uniforms}}, {1, env.view}, {2, env.sampler}};
  for (uint32_t i = 0; i < kMaxProjectors; ++i)
    entries.push_back({3 + i, i < frame.projectors.size() ? projector_texture(frame.projectors[i].projector.texture_path)
                                                          : no_environment.view});
  entries.push_back({7, projector_sampler});
  return device.create_bind_group({.label = label, .layout = frame_layout, .entries = std::move(entries)});
}

void ForwardRenderer::Resources::prepare_frame_group(const frame::FrameData& frame, const std::string& where) {
  const FrameUniforms u = pack_frame_uniforms(frame, where);
  queue.write_buffer(frame_buffer, 0, std::as_bytes(std::span(&u, 1)));
  std::optional<std::pair<std::string, int>> env_key;
  if (frame.environment) env_key = std::pair{frame.environment->image_path.string(), int(frame.environment->mapping)};
  std::vector<std::string> projector_keys;
  for (const frame::ProjectorData& p : frame.projectors) projector_keys.push_back(p.projector.texture_path.string());
  if (frame_group && env_key == bound_environment && projector_keys == bound_projectors) return;
  frame_group = make_frame_group(frame, frame_buffer, "forward frame");
  bound_environment = env_key;
  bound_projectors = std::move(projector_keys);
}

const TextureView& ForwardRenderer::Resources::projector_texture(const std::filesystem::path& path) {
  auto it = projector_textures.find(path.string());
  if (it != projector_textures.end()) return it->second;
  const frame::ProjectorTexture image = frame::load_projector_texture(path);
  std::vector<uint16_t> halfs(image.texels.size() * 4);
  for (size_t i = 0; i < image.texels.size(); ++i)
    for (int c = 0; c < 4; ++c) halfs[i * 4 + c] = glm::packHalf1x16(image.texels[i][c]);
  Texture t = device.create_texture({.label = "projector " + path.filename().string(),
                                     .size = {uint32_t(image.width), uint32_t(image.height)},
                                     .format = TextureFormat::RGBA16Float,
                                     .usage = TextureUsage::TextureBinding | TextureUsage::CopyDst});
  queue.write_texture({.texture = t}, std::as_bytes(std::span(halfs)), {},
                      {uint32_t(image.width), uint32_t(image.height), 1});
  return projector_textures.emplace(path.string(), t.create_view()).first->second;
}

const BindGroup& ForwardRenderer::Resources::lookup_group_of(const frame::FrameData& frame, const frame::DrawItem& item) {
  if (item.probe < 0) return environment_lookup_group;
  const auto it = probes.find(frame.probes[size_t(item.probe)].name);
  return it == probes.end() ? environment_lookup_group : it->second.lookup_group;
}

// Prepare: everything any item of the frame draws with, made now if it is new (buffers, textures
// with their mips, clusters, material bind groups, the pipeline variants of the camera's pass),
// and resolved into one PreparedDraw per item.
void ForwardRenderer::Resources::prepare(const frame::FrameData& frame, const RenderOptions& options) {
  prepare_targets(frame.camera.width, frame.camera.height);
  prepare_frame_group(frame, options.label);
  prepared.resize(frame.draws.size());
  for (size_t i = 0; i < frame.draws.size(); ++i) {
    const frame::DrawItem& item = frame.draws[i];
    const GpuAsset& asset = assets.prepare(item.asset);
    const GpuMaterial& material = materials.get(item, assets);
    PreparedDraw& d = prepared[i];
    d = {.vertices = &asset.vertices, .indices = &asset.indices, .primitive = &asset.primitives[item.mesh][item.primitive],
         .material = &material.bind_group, .material_id = material.id, .lookup = &environment_lookup_group,
         .culling = frame::face_culling(item), .mirror = item.is_mirror()};
    (d.mirror ? *reflective : *lit).prepare(d.culling);
  }
}

// Queue: culls each item against the camera frustum once; survivors get a sort key and their
// resolved pipeline; the list is sorted. The mirrors that survive say which probes are in use.
void ForwardRenderer::Resources::queue_camera(const frame::FrameData& frame, const RenderOptions& options, FrameStats& stats) {
  const frame::Frustum frustum = frame::frustum_from_view_projection(frame.camera.view_projection());
  const glm::mat4& view = frame.camera.view;
  commands.clear();
  probes_used.assign(frame.probes.size(), options.update_unused_probes);
  for (uint32_t i = 0; i < frame.draws.size(); ++i) {
    const frame::DrawItem& item = frame.draws[i];
    if (options.frustum_culling && !frame::intersects(frustum, item.world_bounds)) {
      ++stats.culled;
      continue;
    }
    const PreparedDraw& d = prepared[i];
    if (d.mirror && item.probe >= 0 && size_t(item.probe) < probes_used.size()) probes_used[size_t(item.probe)] = true;
    const glm::vec3 centre = 0.5f * (item.world_bounds.min + item.world_bounds.max);
    const float view_depth = -(view * glm::vec4(centre, 1.0f)).z;
    const ForwardPipeline kind = d.mirror ? ForwardPipeline::Reflective : ForwardPipeline::Lit;
    commands.push_back({.key = encode_sort_key({.pass = uint32_t(ForwardPass::Opaque),
                                                .pipeline = pipeline_key(kind, d.culling.index()),
                                                .material = d.material_id, .depth = view_depth}),
                        .item = i,
                        .pipeline = &(d.mirror ? *reflective : *lit).prepared(d.culling.index()),
                        .draw = &d, .reads_probe = d.mirror});
  }
  if (frame.environment)
    commands.push_back({.key = encode_sort_key({.pass = uint32_t(ForwardPass::Background),
                                                .pipeline = pipeline_key(ForwardPipeline::Background)}),
                        .item = DrawCommand::kBackgroundItem, .pipeline = &background});
  sort_draw_list(commands, options.sort);
  stats.materials = uint32_t(materials.size());
}

// Mirrors read the lookup group of their probe as the probes stage left it (made with the probe's
// textures on its first use); the environment's for a probe that does not exist.
void ForwardRenderer::Resources::resolve_lookups(const frame::FrameData& frame) {
  for (size_t i = 0; i < frame.draws.size(); ++i)
    if (prepared[i].mirror) prepared[i].lookup = &lookup_group_of(frame, frame.draws[i]);
}

// Record: walks a queued list and sets only the state that differs from the previous draw's.
// Everything it binds was resolved by prepare and queue.
void ForwardRenderer::Resources::record(RenderPass& pass, const frame::FrameData& frame, const std::vector<DrawCommand>& list,
                                        const BindGroup& group, glm::ivec4 view, FrameStats& stats) {
  pass.set_bind_group(0, group);
  const RenderPipeline* current_pipeline = nullptr;
  const BindGroup* current_material = nullptr;
  const BindGroup* current_lookup = nullptr;
  const Buffer* current_vertices = nullptr;
  for (const DrawCommand& c : list) {
    if (c.pipeline != current_pipeline) {
      pass.set_pipeline(*c.pipeline);
      current_pipeline = c.pipeline;
    }
    if (!c.draw) {  // the background: a full-screen triangle
      pass.set_push_constants(ShaderStage::Vertex, 0, ObjectPush{glm::mat4(1.0f), view});
      pass.draw(3);
      continue;
    }
    const PreparedDraw& d = *c.draw;
    if (d.material != current_material) {
      pass.set_bind_group(1, *d.material);
      current_material = d.material;
    }
    if (c.reads_probe && d.lookup != current_lookup) {
      pass.set_bind_group(2, *d.lookup);
      current_lookup = d.lookup;
    }
    if (d.vertices != current_vertices) {
      pass.set_vertex_buffer(0, *d.vertices);
      pass.set_index_buffer(*d.indices, IndexFormat::Uint32);
      current_vertices = d.vertices;
    }
    pass.set_push_constants(ShaderStage::Vertex, 0, ObjectPush{frame.draws[c.item].world, view});
    const uint32_t count = c.index_count ? c.index_count : d.primitive->index_count;
    if (count == 0) continue;
    pass.draw_indexed(count, 1, d.primitive->first_index + c.first_index, d.primitive->base_vertex);
    ++stats.drawn;
    stats.triangles += count / 3;
  }
}

RenderedFrame ForwardRenderer::render(const frame::FrameData& frame, const RenderOptions& options) {
  Resources& r = *r_;
  RenderedFrame out;
  out.width = frame.camera.width;
  out.height = frame.camera.height;
  out.stats.draw_items = uint32_t(frame.draws.size());

  // The stages of a frame, in order (docs/architecture.md); each is timed on the CPU.
  auto start = Clock::now();
  r.prepare(frame, options);
  out.stats.cpu_prepare_ms = ms_since(start);

  start = Clock::now();
  r.queue_camera(frame, options, out.stats);
  out.stats.cpu_queue_ms = ms_since(start);

  start = Clock::now();
  CommandEncoder encoder = r.device.create_command_encoder({.label = options.label});
  // Probes first: the main pass reads what they render this frame.
  out.probes = r.update_probes(encoder, frame, options, options.label);
  r.resolve_lookups(frame);
  out.stats.cpu_probes_ms = ms_since(start);

  start = Clock::now();
  {
    RenderPass pass = encoder.begin_render_pass(
        {.label = "forward main",
         .color_attachments = {{.view = r.color.create_view(), .clear_value = {0, 0, 0, 1}}},
         .depth_stencil_attachment = RenderPassDepthStencilAttachment{.view = r.depth.create_view()}});
    r.record(pass, frame, r.commands, r.frame_group, glm::ivec4(0), out.stats);
  }
  CommandBuffer commands = encoder.finish();
  out.stats.cpu_record_ms = ms_since(start);

  r.queue.submit(commands);
  if (options.read_back) out.rgba = r.queue.read_texture(r.color);
  out.passes = commands.pass_reports();
  // Each probe's GPU time: the passes recorded while it was updated.
  for (ProbeReport& p : out.probes)
    for (size_t i = p.first_pass; i < p.pass_end; ++i) {
      const gpu::PassReport& pass = out.passes[i];
      if (pass.gpu_time_ms <= 0) continue;
      p.gpu_ms += pass.gpu_time_ms;
      if (!pass.compute) p.render_gpu_ms += pass.gpu_time_ms;
    }
  return out;
}

}  // namespace specula::render
