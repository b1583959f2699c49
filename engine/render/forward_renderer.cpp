#include "render/forward_renderer.h"

#include <chrono>
#include <stdexcept>

#include "frame/frustum.h"
#include "frame/probe_schedule.h"
#include "render/batch_buffers.h"
#include "render/batched_recording.h"
#include "render/draw_recording.h"
#include "render/forward_layouts.h"
#include "render/frame_bindings.h"
#include "render/gpu_assets.h"
#include "render/material_cache.h"
#include "render/prepared_draw.h"
#include "render/probe_passes.h"
#include "render/surface_pipelines.h"

namespace specula::render {
namespace {

using namespace specula::gpu;
using Clock = std::chrono::steady_clock;

constexpr TextureFormat kColorFormat = TextureFormat::RGBA8UnormSrgb;
constexpr TextureFormat kDepthFormat = TextureFormat::Depth32Float;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The camera pass's lit or reflective surface pipeline, in its face-culling and shader variants.
SurfacePipelines camera_surface(const Device& device, std::string label, PipelineLayout layout, ShaderModule vertex,
                                ShaderModule fragment, uint32_t samples) {
  return SurfacePipelines(
      [&device, label = std::move(label), layout = std::move(layout), vertex = std::move(vertex),
       fragment = std::move(fragment), samples](const PrimitiveState& primitive, std::vector<SpecializationConstant> constants) {
        return device.create_render_pipeline(
            {.label = label, .layout = layout, .vertex = {.module = vertex, .buffers = {forward_vertex_layout()}},
             .fragment = FragmentState{.module = fragment, .targets = {{.format = kColorFormat}},
                                       .constants = std::move(constants)},
             .primitive = primitive,
             .depth_stencil = DepthStencilState{.format = kDepthFormat, .depth_compare = CompareFunction::Less},
             .sample_count = samples});
      },
      FrontFace::Ccw);
}

ShaderModule shader(const Device& device, ShaderStage stage, const char* path,
                    std::vector<std::pair<std::string, std::string>> defines = {}) {
  return device.create_shader_module({.source = {.stage = stage, .path = path, .defines = std::move(defines)}});
}

// The camera pass's pipelines for one sample count: surfaces (per-material and, from the first
// batched frame, batched) and the sky behind them.
struct CameraPipelines {
  SurfacePipelines lit, reflective;
  std::optional<SurfacePipelines> batched_lit, batched_reflective;
  RenderPipeline background;

  CameraPipelines(const Device& d, const ForwardLayouts& layouts, uint32_t samples)
      : lit(camera_surface(d, "forward lit", layouts.surface, shader(d, ShaderStage::Vertex, "forward/mesh.vert"),
                           shader(d, ShaderStage::Fragment, "forward/lit.frag"), samples)),
        reflective(camera_surface(d, "forward reflective", layouts.reflective,
                                  shader(d, ShaderStage::Vertex, "forward/mesh.vert"),
                                  shader(d, ShaderStage::Fragment, "forward/lit.frag", {{"REFLECTIVE", "1"}}), samples)),
        background(d.create_render_pipeline(
            {.label = "forward background", .layout = layouts.background,
             .vertex = {.module = shader(d, ShaderStage::Vertex, "forward/sky.vert")},
             .fragment = FragmentState{.module = shader(d, ShaderStage::Fragment, "forward/sky.frag"),
                                       .targets = {{.format = kColorFormat}}},
             .depth_stencil = DepthStencilState{.format = kDepthFormat, .depth_write_enabled = false,
                                                .depth_compare = CompareFunction::LessEqual},
             .sample_count = samples})),
        samples_(samples) {}

  void prepare_batched(const Device& device, const ForwardLayouts& layouts) {
    if (batched_lit) return;
    const std::pair<std::string, std::string> batched{"BATCHED", "1"};
    batched_lit.emplace(camera_surface(device, "forward batched lit", layouts.batched_surface,
                                       shader(device, ShaderStage::Vertex, "forward/mesh.vert", {batched}),
                                       shader(device, ShaderStage::Fragment, "forward/lit.frag", {batched}), samples_));
    batched_reflective.emplace(camera_surface(device, "forward batched reflective", layouts.batched_reflective,
                                              shader(device, ShaderStage::Vertex, "forward/mesh.vert", {batched}),
                                              shader(device, ShaderStage::Fragment, "forward/lit.frag",
                                                     {batched, {"REFLECTIVE", "1"}}),
                                              samples_));
  }

 private:
  uint32_t samples_;
};

}  // namespace


ParaboloidMethod paraboloid_method_of(const scene::EnvironmentProbe& probe, ParaboloidMethod option) {
  if (probe.mapping != envmap::Mapping::DualParaboloid) return ParaboloidMethod::FromCube;
  switch (probe.render) {
    case scene::ProbeRender::Default: return option;
    case scene::ProbeRender::Direct: return ParaboloidMethod::DirectAlways;
    case scene::ProbeRender::FromCube:
    case scene::ProbeRender::Traced: return ParaboloidMethod::FromCube;
  }
  return option;
}

void apply_batching(Batching batching, RenderOptions& options) {
  options.sort = batching == Batching::None ? SortMode::None : SortMode::State;
  options.materials = batching == Batching::Atlas ? MaterialBinding::Atlas : MaterialBinding::PerMaterial;
}

// The renderer's state, one member per concern, each owned here and used through its own type.
struct ForwardRenderer::Resources {
  const Device& device;
  Queue& queue;
  ForwardLayouts layouts;
  GpuAssets assets;
  MaterialCache materials;
  FrameBindings bindings;
  // The camera pass's pipelines for 1 and 4 samples, each made on the first frame that needs it.
  std::optional<CameraPipelines> single_sampled, multisampled;
  CameraPipelines* camera = nullptr;  // this frame's
  BatchBuffers batch;
  ProbePasses probes;
  Texture color, depth;
  Texture multisampled_color;  // MSAA: the pass draws here and resolves into `color`
  std::vector<PreparedDraw> prepared;  // one per FrameData::draws entry, reused across frames
  std::vector<DrawCommand> commands;   // the camera's queued draws, reused across frames
  std::vector<bool> visible;           // per FrameData::draws: survived the camera's culling
  std::vector<bool> probes_used;       // per FrameData::probes: read by a mirror the camera sees
  std::vector<uint32_t> material_ids;  // per FrameData::draws: its MaterialCache id (batched frames)

  Resources(const Device& d, Queue& q, ForwardLayouts l, TextureCompressionOptions textures)
      : device(d), queue(q), layouts(std::move(l)), assets(d, q, textures), materials(d, q, layouts.material),
        bindings(d, q, layouts.frame), batch(d, q, layouts.batch, std::move(textures)), probes(d, q, layouts) {}

  void prepare_camera_pipelines(uint32_t samples) {
    std::optional<CameraPipelines>& slot = samples == 1 ? single_sampled : multisampled;
    if (!slot) slot.emplace(device, layouts, samples);
    camera = &*slot;
  }

  void prepare_targets(uint32_t width, uint32_t height, uint32_t samples) {
    const bool resized = !color || color.width() != width || color.height() != height;
    if (resized)
      color = device.create_texture({.label = "forward colour", .size = {width, height}, .format = kColorFormat,
                                     .usage = TextureUsage::RenderAttachment | TextureUsage::CopySrc |
                                              TextureUsage::TextureBinding});
    if (!resized && depth.descriptor().sample_count == samples) return;
    depth = device.create_texture({.label = "forward depth", .size = {width, height}, .sample_count = samples,
                                   .format = kDepthFormat, .usage = TextureUsage::RenderAttachment});
    multisampled_color = samples == 1 ? Texture()
                                      : device.create_texture({.label = "forward multisampled colour",
                                                               .size = {width, height}, .sample_count = samples,
                                                               .format = kColorFormat,
                                                               .usage = TextureUsage::RenderAttachment});
  }

  // Prepare: everything any item of the frame draws with, made now if it is new (buffers,
  // textures with their mips, clusters, material bind groups, the pipeline variants of the
  // camera's pass), and resolved into one PreparedDraw per item.
  void prepare(const frame::FrameData& frame, const RenderOptions& options) {
    if (options.msaa != 1 && options.msaa != 4)
      throw std::invalid_argument(options.label + ": msaa must be 1 or 4 samples, not " + std::to_string(options.msaa));
    prepare_targets(frame.camera.width, frame.camera.height, options.msaa);
    prepare_camera_pipelines(options.msaa);
    bindings.prepare(frame, options.label);
    prepared.resize(frame.draws.size());
    const bool batched = options.materials == MaterialBinding::Atlas;
    if (batched) camera->prepare_batched(device, layouts);
    material_ids.resize(frame.draws.size());
    // Batched passes draw every material of a batch with one pipeline: theirs read the features
    // from the material table and take only the frame's counts.
    const FrameVariant variant = frame_variant(frame, options.shader_variants, batched);
    for (size_t i = 0; i < frame.draws.size(); ++i) {
      const frame::DrawItem& item = frame.draws[i];
      const GpuAsset& asset = assets.prepare(item.asset);
      const GpuMaterial& material = materials.get(item, assets);
      PreparedDraw& d = prepared[i];
      d = {.vertices = &asset.vertices, .indices = &asset.indices, .primitive = &asset.primitives[item.mesh][item.primitive],
           .material = &material.bind_group, .material_id = material.id, .lookup = nullptr, .blend_lookup = nullptr,
           .culling = frame::face_culling(item), .variant = variant.of(material.features), .mirror = item.is_mirror()};
      material_ids[i] = material.id;
      surface(d.mirror, options).prepare(d.culling, d.variant);
    }
    if (batched) batch.prepare(frame, materials, material_ids, prepared, max_passes(frame, options), options.atlas, options.label);
  }

  // The camera pass's surface pipelines for a mirror or not, as the material binding draws them.
  SurfacePipelines& surface(bool mirror, const RenderOptions& options) {
    if (options.materials == MaterialBinding::Atlas) return mirror ? *camera->batched_reflective : *camera->batched_lit;
    return mirror ? camera->reflective : camera->lit;
  }

  // The most passes one frame can record draws in: the camera's, and every face of every probe.
  static uint32_t max_passes(const frame::FrameData& frame, const RenderOptions& options) {
    uint32_t passes = 1;
    for (const frame::ProbeData& p : frame.probes)
      passes += paraboloid_method_of(p.probe, options.paraboloid) == ParaboloidMethod::DirectAlways
                    ? frame::kDualParaboloidProbeFaces
                    : frame::kCubeProbeFaces;
    return passes;
  }

  void queue_camera(const frame::FrameData& frame, const RenderOptions& options, FrameStats& stats);

  uint32_t surface_pipeline_count() const {
    size_t n = probes.surface_pipeline_count();
    for (const auto* c : {&single_sampled, &multisampled})
      if (*c)
        n += (*c)->lit.size() + (*c)->reflective.size() + ((*c)->batched_lit ? (*c)->batched_lit->size() : 0) +
             ((*c)->batched_reflective ? (*c)->batched_reflective->size() : 0);
    return uint32_t(n);
  }

  // Mirrors read the lookup groups of their probes as the probes stage left them: their own, and
  // the one blended in (or, without one, a group that says so).
  void resolve_lookups(const frame::FrameData& frame) {
    for (size_t i = 0; i < frame.draws.size(); ++i) {
      if (!prepared[i].mirror) continue;
      prepared[i].lookup = &probes.lookup_group(frame, frame.draws[i].probe);
      prepared[i].blend_lookup = &probes.lookup_group(frame, frame.draws[i].blend_probe);
    }
  }
};

// Queue: culls each item against the camera frustum once; survivors get a sort key and their
// resolved pipeline; the list is sorted. The mirrors that survive say which probes are in use.
void ForwardRenderer::Resources::queue_camera(const frame::FrameData& frame, const RenderOptions& options, FrameStats& stats) {
  const frame::Frustum frustum = frame::frustum_from_view_projection(frame.camera.view_projection());
  const glm::mat4& view = frame.camera.view;
  commands.clear();
  visible.assign(frame.draws.size(), false);
  for (uint32_t i = 0; i < frame.draws.size(); ++i) {
    const frame::DrawItem& item = frame.draws[i];
    if (options.frustum_culling && !frame::intersects(frustum, item.world_bounds)) {
      ++stats.culled;
      continue;
    }
    visible[i] = true;
    const PreparedDraw& d = prepared[i];
    const glm::vec3 centre = 0.5f * (item.world_bounds.min + item.world_bounds.max);
    const float view_depth = -(view * glm::vec4(centre, 1.0f)).z;
    const ForwardPipeline kind = d.mirror ? ForwardPipeline::Reflective : ForwardPipeline::Lit;
    commands.push_back({.key = encode_sort_key({.pass = uint32_t(ForwardPass::Opaque),
                                                .pipeline = pipeline_key(kind, d.culling.index(), d.variant.material_features),
                                                .material = d.material_id, .depth = view_depth}),
                        .item = i,
                        .pipeline = &surface(d.mirror, options).prepared(d.culling, d.variant),
                        .draw = &d, .reads_probe = d.mirror});
  }
  if (frame.environment)
    commands.push_back({.key = encode_sort_key({.pass = uint32_t(ForwardPass::Background),
                                                .pipeline = pipeline_key(ForwardPipeline::Background)}),
                        .item = DrawCommand::kBackgroundItem, .pipeline = &camera->background});
  sort_draw_list(commands, options.sort);
  stats.materials = uint32_t(materials.size());
  probes_used = frame::probes_in_use(frame, visible);
  if (options.update_unused_probes) probes_used.assign(probes_used.size(), true);
}

ForwardRenderer::ForwardRenderer(const Device& device, Queue& queue, TextureCompressionOptions textures)
    : r_(std::make_unique<Resources>(device, queue, make_forward_layouts(device), std::move(textures))) {}

ForwardRenderer::~ForwardRenderer() = default;

std::optional<envmap::EnvMap> ForwardRenderer::read_probe(const std::string& name) const { return r_->probes.read(name); }

const Texture& ForwardRenderer::color_target() const { return r_->color; }

std::vector<SurfaceVariant> ForwardRenderer::surface_variants() const {
  std::vector<SurfaceVariant> out;
  auto add = [&](const std::string& name, const SurfacePipelines* s) {
    if (!s) return;
    for (const SurfacePipelines::Made& m : s->made()) out.push_back({name, m.culling, m.variant});
  };
  for (const auto* camera : {&r_->single_sampled, &r_->multisampled}) {
    if (!*camera) continue;
    const std::string samples = camera == &r_->multisampled ? " x4" : "";
    add("camera lit" + samples, &(*camera)->lit);
    add("camera reflective" + samples, &(*camera)->reflective);
    add("camera batched lit" + samples, (*camera)->batched_lit ? &*(*camera)->batched_lit : nullptr);
    add("camera batched reflective" + samples, (*camera)->batched_reflective ? &*(*camera)->batched_reflective : nullptr);
  }
  r_->probes.surface_variants(out);
  return out;
}

const TextureCompressionStats& ForwardRenderer::texture_compression() const { return r_->assets.compression_stats(); }

const TextureCompressionStats& ForwardRenderer::atlas_compression() const { return r_->batch.atlas().compression_stats(); }

RenderedFrame ForwardRenderer::render(const frame::FrameData& frame, const RenderOptions& options) {
  Resources& r = *r_;
  RenderedFrame out;
  out.width = frame.camera.width;
  out.height = frame.camera.height;
  out.stats.draw_items = uint32_t(frame.draws.size());

  // The stages of a frame, in order (docs/architecture.md); each is timed on the CPU.
  const auto stage = [&](FrameStage which, auto&& work) {
    if (options.stage_observer) options.stage_observer->begin(which);
    const auto start = Clock::now();
    work();
    const double ms = ms_since(start);
    if (options.stage_observer) options.stage_observer->end(which);
    return ms;
  };
  out.stats.cpu_prepare_ms = stage(FrameStage::Prepare, [&] { r.prepare(frame, options); });
  out.stats.texture_bytes = r.assets.texture_bytes();
  out.stats.cpu_queue_ms = stage(FrameStage::Queue, [&] { r.queue_camera(frame, options, out.stats); });

  const bool batched = options.materials == MaterialBinding::Atlas;
  BatchBuffers* batch = batched ? &r.batch : nullptr;
  if (batched) {
    r.batch.begin_frame();
    out.stats.atlas_pages = uint32_t(r.batch.atlas().page_count());
    out.stats.atlas_bytes = r.batch.atlas().bytes();
    out.stats.atlas_texture_bytes = r.batch.atlas().texture_bytes();
  }
  CommandEncoder encoder = r.device.create_command_encoder({.label = options.label});
  out.stats.cpu_probes_ms = stage(FrameStage::Probes, [&] {
    // Probes first: the main pass reads what they render this frame.
    out.probes = r.probes.update(encoder, frame, r.prepared, r.probes_used, r.bindings, batch, options, options.label);
    r.resolve_lookups(frame);
  });

  CommandBuffer commands;
  out.stats.cpu_record_ms = stage(FrameStage::Record, [&] {
    {
      RenderPass pass = encoder.begin_render_pass(
          {.label = "forward main",
           .color_attachments = {r.multisampled_color
                                     ? RenderPassColorAttachment{.view = r.multisampled_color.create_view(),
                                                                 .resolve_target = r.color.create_view(),
                                                                 .store_op = StoreOp::Discard,
                                                                 .clear_value = {0, 0, 0, 1}}
                                     : RenderPassColorAttachment{.view = r.color.create_view(),
                                                                 .clear_value = {0, 0, 0, 1}}},
           .depth_stencil_attachment = RenderPassDepthStencilAttachment{.view = r.depth.create_view()}});
      if (batched)
        record_batched(pass, r.commands, r.bindings.camera_group(), glm::ivec4(0), r.batch, out.stats);
      else
        record_draws(pass, frame, r.commands, r.bindings.camera_group(), glm::ivec4(0), out.stats);
    }
    commands = encoder.finish();
  });

  stage(FrameStage::Submit, [&] {
    if (batched) r.batch.upload();  // the instances and indirect draws the passes appended
    r.queue.submit(commands);
    if (options.read_back) out.rgba = r.queue.read_texture(r.color);
  });
  out.passes = commands.pass_reports();
  out.stats.surface_pipelines = r.surface_pipeline_count();
  // Each probe's GPU time: the passes recorded while it was updated.
  for (ProbeReport& p : out.probes)
    for (size_t i = p.first_pass; i < p.pass_end; ++i) {
      const gpu::PassReport& pass = out.passes[i];
      if (pass.gpu_time_ms <= 0) continue;
      p.gpu_ms += pass.gpu_time_ms;
      if (!pass.compute && !pass.copy) p.render_gpu_ms += pass.gpu_time_ms;
    }
  return out;
}

}  // namespace specula::render
