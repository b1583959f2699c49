// Probe updates (docs/probes.md): before the camera's pass, every probe that a visible mirror
// reads is brought up to date as its policy asks (frame/probe_schedule.h): cube faces one pass
// per face with per-face culling, or six at once in a multiview pass; a dual-paraboloid probe
// directly in two warped passes; every other mapping converted from the cube on the GPU; mip
// chains rebuilt after each update.
#include "render/probe_passes.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <chrono>
#include <optional>

#include "frame/frustum.h"
#include "frame/probe_views.h"
#include "render/batched_recording.h"
#include "render/draw_recording.h"
#include "render/forward_layouts.h"
#include "render/frame_uniforms.h"
#include "render/half_texels.h"
#include "render/environment_brdf.h"
#include "render/mesh_lods.h"
#include "render/probe_lookup.h"
#include "render/probe_readback.h"

namespace specula::render {
namespace {

using namespace specula::gpu;

constexpr TextureFormat kDepthFormat = TextureFormat::Depth32Float;

// The camera's rotation world <- eye: hemispherical maps are made in eye space.
glm::mat3 world_from_eye(const frame::FrameData& frame) { return glm::mat3(glm::inverse(frame.camera.view)); }

// A single level, single (or multiview: every) layer view of a probe texture for a pass.
TextureView attachment_view(const Texture& t, int layer) {
  if (layer < 0) return t.create_view({.dimension = TextureViewDimension::D2Array, .mip_level_count = 1});
  return t.create_view({.dimension = TextureViewDimension::D2, .mip_level_count = 1,
                        .base_array_layer = uint32_t(layer), .array_layer_count = 1});
}

Texture empty_texture(const Device& device, const char* label, uint32_t layers) {
  return device.create_texture({.label = label, .size = {1, 1, layers}, .format = TextureFormat::RGBA16Float,
                                .usage = TextureUsage::TextureBinding | TextureUsage::CopyDst});
}

// An item the probe can see at all, with what every face pass needs of it, found once per
// update: its sort key (the distance is to the probe, whatever the face), the level of detail
// drawn (its index range and clusters) and where its clusters' world boxes start.
struct InRange {
  uint32_t item;
  uint64_t key;
  frame::FaceCulling culling;
  uint32_t first_index, index_count;         // of the level; 0, 0: the whole primitive at full detail
  const std::vector<MeshCluster>* clusters;  // the level's
  size_t first_box;  // its clusters' boxes in ProbeItems::cluster_boxes (none with one cluster)
  // Its clusters' cone tests in ProbeItems::cluster_facing, when it is single-sided and its
  // clusters are culled; otherwise none, and every cluster may face the probe.
  std::optional<size_t> first_facing;
};
struct ProbeItems {
  std::vector<InRange> in_range;
  std::vector<frame::Aabb> cluster_boxes;
  std::vector<uint8_t> cluster_facing;  // 0: every triangle of the cluster faces away from the probe
  uint64_t triangles = 0;
};

}  // namespace

struct ProbePasses::Scratch {
  ProbeItems items;
  std::vector<DrawCommand> face_list;
};

ProbePasses::~ProbePasses() = default;

ProbePasses::ProbePasses(const Device& device, Queue& queue, ForwardLayouts layouts)
    : device_(device), queue_(queue), layouts_(std::move(layouts)),
      sampler_(device.create_sampler({.label = "probe sampler", .mag_filter = FilterMode::Linear,
                                      .min_filter = FilterMode::Linear, .mipmap_filter = FilterMode::Linear})),
      wrap_sampler_(device.create_sampler({.label = "probe sampler (wraps in s)", .address_mode_u = AddressMode::Repeat,
                                           .mag_filter = FilterMode::Linear, .min_filter = FilterMode::Linear,
                                           .mipmap_filter = FilterMode::Linear})),
      empty_cube_(empty_texture(device, "no cube probe", 6)), empty_layers_(empty_texture(device, "no layered probe", 1)),
      environment_brdf_(create_environment_brdf_table(device, queue)),
      environment_reflection_(device, queue, layouts_.probe, environment_brdf_.create_view(),
                              empty_layers_.create_view({.dimension = TextureViewDimension::D2Array}), sampler_),
      scratch_(std::make_unique<Scratch>()) {
  // Surfaces without a probe read the distant environment through the same bind group slot.
  Buffer lookup = device.create_buffer({.label = "environment lookup", .size = sizeof(ProbeLookupUniforms),
                                        .usage = BufferUsage::Uniform | BufferUsage::CopyDst});
  const ProbeLookupUniforms none{};
  queue.write_buffer(lookup, 0, std::as_bytes(std::span(&none, 1)));
  environment_lookup_ = device.create_bind_group(
      {.label = "environment lookup", .layout = layouts_.probe,
       .entries = {{0, BufferBinding{lookup}}, {1, empty_cube_.create_view({.dimension = TextureViewDimension::Cube})},
                   {2, empty_layers_.create_view({.dimension = TextureViewDimension::D2Array})}, {3, sampler_},
                   {4, environment_brdf_.create_view()},
                   {5, empty_cube_.create_view({.dimension = TextureViewDimension::Cube})}}});
}

const BindGroup& ProbePasses::lookup_group(const frame::FrameData& frame, int probe) const {
  if (probe < 0 && prefiltered_environment_) return *prefiltered_environment_;
  if (probe < 0 || size_t(probe) >= frame.probes.size()) return environment_lookup_;
  const auto it = probes_.find(frame.probes[size_t(probe)].name);
  return it == probes_.end() ? environment_lookup_ : it->second.lookup_group;
}

std::string probe_label(const std::string& name) { return "probe '" + name + "'"; }

ProbePasses::Pipelines& ProbePasses::pipelines() {
  if (!pipelines_)
    pipelines_.emplace(
        Pipelines{.converter = ProbeConverter(device_), .mips = ProbeMipBuilder(device_), .filter = ProbeFilter(device_)});
  return *pipelines_;
}

ProbePasses::Pipelines::Pair& ProbePasses::pipeline(PassKind kind, bool batched) {
  std::optional<Pipelines::Pair>& slot = pipelines().pairs[size_t(kind) * 2 + (batched ? 1 : 0)];
  if (slot) return *slot;
  const bool paraboloid = kind == PassKind::ParaboloidFront || kind == PassKind::ParaboloidBack;
  const uint32_t mask = kind == PassKind::Multiview ? 0x3Fu : 0u;
  const FrontFace front = kind == PassKind::ParaboloidBack ? FrontFace::Ccw : FrontFace::Cw;
  const std::string label = kind == PassKind::Face        ? "face"
                            : kind == PassKind::Multiview ? "multiview"
                            : kind == PassKind::ParaboloidFront ? "paraboloid front" : "paraboloid back";
  std::vector<std::pair<std::string, std::string>> defines = {{"LINEAR_OUTPUT", "1"}};
  if (paraboloid) defines.emplace_back("PARABOLOID", "1");
  if (batched) defines.emplace_back("BATCHED", "1");
  const PipelineLayout& surface_layout = batched ? layouts_.batched_surface : layouts_.surface;
  auto module = [&](ShaderStage stage, const char* path) {
    return device_.create_shader_module({.source = {.stage = stage, .path = path, .defines = defines}});
  };
  const VertexBufferLayout vertex_layout = forward_vertex_layout();
  const ShaderModule vertex = module(ShaderStage::Vertex, "forward/mesh.vert");
  const ShaderModule fragment = module(ShaderStage::Fragment, "forward/lit.frag");
  Pipelines::Pair pair{
      .lit = SurfacePipelines(
          [this, label, vertex, fragment, vertex_layout, mask, surface_layout](const PrimitiveState& primitive,
                                                                               std::vector<SpecializationConstant> constants) {
            return device_.create_render_pipeline(
                {.label = "probe lit " + label, .layout = surface_layout,
                 .vertex = {.module = vertex, .buffers = {vertex_layout}},
                 .fragment = FragmentState{.module = fragment, .targets = {{.format = kProbeFormat}},
                                           .constants = std::move(constants)},
                 .primitive = primitive,
                 .depth_stencil = DepthStencilState{.format = kDepthFormat, .depth_compare = CompareFunction::Less},
                 .multiview_mask = mask});
          },
          front)};
  pair.background = device_.create_render_pipeline(
      {.label = "probe background " + label, .layout = layouts_.background,
       .vertex = {.module = module(ShaderStage::Vertex, "forward/sky.vert")},
       .fragment = FragmentState{.module = module(ShaderStage::Fragment, "forward/sky.frag"), .targets = {{.format = kProbeFormat}}},
       .depth_stencil = DepthStencilState{.format = kDepthFormat, .depth_write_enabled = false,
                                          .depth_compare = CompareFunction::LessEqual},
       .multiview_mask = mask});
  return *(slot = std::move(pair));
}

void ProbePasses::surface_variants(std::vector<SurfaceVariant>& out) const {
  if (!pipelines_) return;
  static const char* const kinds[kPassKinds] = {"face", "multiview", "paraboloid front", "paraboloid back"};
  for (size_t slot = 0; slot < pipelines_->pairs.size(); ++slot) {
    if (!pipelines_->pairs[slot]) continue;
    const std::string name = std::string("probe ") + (slot % 2 ? "batched " : "") + kinds[slot / 2];
    for (const SurfacePipelines::Made& m : pipelines_->pairs[slot]->lit.made()) out.push_back({name, m.culling, m.variant});
  }
}

size_t ProbePasses::surface_pipeline_count() const {
  size_t n = 0;
  if (pipelines_)
    for (const auto& pair : pipelines_->pairs) n += pair ? pair->lit.size() : 0;
  return n;
}

ProbeResources& ProbePasses::resources(CommandEncoder& encoder, const frame::ProbeData& probe, bool direct,
                                       const RenderOptions& options) {
  const envmap::Mapping mapping = probe.probe.mapping;
  const int size = probe.probe.size;
  const bool traced = probe.probe.render == scene::ProbeRender::Traced && options.probe_texels != nullptr;
  auto it = probes_.find(probe.name);
  if (it != probes_.end() && it->second.mapping == mapping && it->second.size == size && it->second.direct == direct &&
      it->second.traced == traced)
    return it->second;
  const std::string label = probe_label(probe.name);
  ProbeResources r;
  r.mapping = mapping;
  r.size = size;
  r.direct = direct;
  r.traced = traced;
  if (!direct && !traced) r.cube = create_probe_texture(device_, envmap::Mapping::Cube, size, label + " cube");
  // Every map has the full chain: levels 1.. hold the radiance prefiltered per roughness.
  if (mapping == envmap::Mapping::Cube && !traced) {
    r.map = r.cube;
  } else {
    gpu::TextureDescriptor d = probe_texture_descriptor(mapping, size, label + " map");
    if (traced) d.usage = d.usage | TextureUsage::CopyDst;
    r.map = device_.create_texture(d);
  }
  r.filter_pyramid = create_prefilter_pyramid(device_, r.map);
  const envmap::LayerExtent extent = envmap::layer_extent(direct ? mapping : envmap::Mapping::Cube, size);
  const uint32_t layers = direct ? frame::kDualParaboloidProbeFaces : frame::kCubeProbeFaces;
  if (!traced)
    r.depth = device_.create_texture({.label = label + " depth", .size = {uint32_t(extent.width), uint32_t(extent.height), layers},
                                     .format = kDepthFormat, .usage = TextureUsage::RenderAttachment});
  const uint64_t map_bytes = 2 * probe_texture_bytes(mapping, size);  // the map and its prefilter pyramid
  r.memory_bytes = map_bytes + (r.cube && mapping != envmap::Mapping::Cube ? probe_texture_bytes(envmap::Mapping::Cube, size) : 0) +
                   (traced ? 0 : uint64_t(extent.width) * uint64_t(extent.height) * layers * 4);
  r.frame_buffer = device_.create_buffer({.label = label + " views", .size = sizeof(FrameUniforms),
                                         .usage = BufferUsage::Uniform | BufferUsage::CopyDst});
  r.lookup_buffer = device_.create_buffer({.label = label + " lookup", .size = sizeof(ProbeLookupUniforms),
                                          .usage = BufferUsage::Uniform | BufferUsage::CopyDst});
  const bool cube = mapping == envmap::Mapping::Cube;
  const bool wraps = envmap::is_panorama(mapping);
  r.lookup_group = device_.create_bind_group(
      {.label = label + " lookup", .layout = layouts_.probe,
       .entries = {{0, BufferBinding{r.lookup_buffer}},
                   {1, (cube ? r.map : empty_cube_).create_view({.dimension = TextureViewDimension::Cube})},
                   {2, (cube ? empty_layers_ : r.map).create_view({.dimension = TextureViewDimension::D2Array})},
                   {3, wraps ? wrap_sampler_ : sampler_},
                   {4, environment_brdf_.create_view()},
                   {5, (cube ? r.filter_pyramid : empty_cube_).create_view({.dimension = TextureViewDimension::Cube})}}});
  // A time-sliced probe shows faces it has not rendered yet: they start black, not undefined. A
  // traced map is written whole before this frame's commands run (a queue write), so a clear
  // recorded here would wipe it.
  const Texture& target = direct ? r.map : r.cube;
  for (uint32_t layer = 0; !traced && layer < layers; ++layer)
    encoder.begin_render_pass({.label = label + " clear " + std::to_string(layer),
                               .color_attachments = {{.view = attachment_view(target, int(layer)), .clear_value = options.probe_clear}}});
  return probes_.insert_or_assign(probe.name, std::move(r)).first->second;
}

namespace {

// `texel_angle` > 0: each item at the coarsest level of detail within it (mesh_lods.h). `cones`:
// single-sided items' clusters are tested against the probe's position once per update (their
// facing does not depend on the face). Double-sided items show both faces, so their clusters are
// never dropped for facing away; mirrored ones are left to the rasterizer too. A direct
// paraboloid's warp is not a projection, so its passes keep every cluster its plane passes.
void items_in_range(const frame::FrameData& frame, const std::vector<PreparedDraw>& prepared, int p, uint32_t face_count,
                    bool cull_clusters, bool cones, float texel_angle, ProbeItems& out) {
  const frame::ProbeData& probe = frame.probes[size_t(p)];
  out.in_range.clear();
  out.cluster_boxes.clear();
  out.cluster_facing.clear();
  out.triangles = 0;
  for (uint32_t i = 0; i < frame.draws.size(); ++i) {
    const frame::DrawItem& item = frame.draws[i];
    if (!frame::probe_sees(frame, p, face_count, item)) continue;
    const PreparedDraw& d = prepared[i];
    const GpuPrimitive& prim = *d.primitive;
    const glm::vec3 centre = 0.5f * (item.world_bounds.min + item.world_bounds.max);
    const uint64_t key = encode_sort_key({.pass = uint32_t(ForwardPass::Opaque),
                                          .pipeline = pipeline_key(ForwardPipeline::Lit, d.culling.index(),
                                                                   d.variant.material_features),
                                          .material = d.material_id, .depth = glm::distance(centre, probe.position)});
    const int level = texel_angle > 0.0f && !prim.lods.empty()
                          ? choose_lod(prim.lods, max_scale(item.world), item.world_bounds, probe.position, texel_angle)
                          : -1;
    const MeshLod* lod = level >= 0 ? &prim.lods[size_t(level)] : nullptr;
    const std::vector<MeshCluster>& clusters = lod ? lod->clusters : prim.clusters;
    out.in_range.push_back({i, key, d.culling, lod ? lod->first_index : 0u, lod ? lod->index_count : 0u, &clusters,
                            out.cluster_boxes.size(), std::nullopt});
    if (cull_clusters && clusters.size() > 1)
      for (const MeshCluster& c : clusters) out.cluster_boxes.push_back(frame::transform_aabb(item.world, c.bounds));
    if (cull_clusters && cones && face_count == frame::kCubeProbeFaces && d.culling.cull_back && !d.culling.mirrored &&
        !clusters.empty()) {
      out.in_range.back().first_facing = out.cluster_facing.size();
      const glm::vec3 eye = glm::vec3(glm::inverse(item.world) * glm::vec4(probe.position, 1.0f));
      for (const MeshCluster& c : clusters) out.cluster_facing.push_back(cone_faces_away(c.cone, eye) ? 0 : 1);
    }
    out.triangles += prim.index_count / 3;
  }
}

// The probe's six cube-face views (the paraboloid passes warp in the vertex shader instead).
FrameUniforms probe_views(const frame::FrameData& frame, const frame::ProbeData& probe, const std::string& where) {
  FrameUniforms u = pack_frame_uniforms(frame, where);
  u.camera_position = glm::vec4(probe.position, 1.0f);
  u.probe_range = {probe.probe.near, probe.probe.far, 0.0f, 0.0f};
  for (uint32_t f = 0; f < frame::kCubeProbeFaces; ++f) {
    u.view_proj[f] = frame::cube_face_view_projection(probe.position, f, probe.probe.near, probe.probe.far);
    u.inverse_view_proj[f] = glm::inverse(u.view_proj[f]);
  }
  return u;
}

// The culling plane of a direct paraboloid half: z = centre.z, the clip plane of the warp; the
// other five planes always pass.
frame::Frustum paraboloid_half(const glm::vec3& centre, int layer) {
  frame::Frustum half{};
  half.planes.fill(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  const float side = layer == 0 ? 1.0f : -1.0f;
  half.planes[0] = glm::vec4(0.0f, 0.0f, side, -side * centre.z);
  return half;
}

// One pass's queue: the items in range culled against `frustum` (none: all of them), each split
// into its runs of visible clusters, drawn plain with the pass's pipelines (one bounce; the
// probe's own readers are already left out), then sorted, into `list`.
void queue_face(const frame::FrameData& frame, const std::vector<PreparedDraw>& prepared, const ProbeItems& items,
                SurfacePipelines& lit, const RenderPipeline& background, const frame::Frustum* frustum,
                const RenderOptions& options, std::vector<DrawCommand>& list) {
  const bool cull_clusters = options.probe_culling;
  list.clear();
  for (const InRange& candidate : items.in_range) {
    const uint32_t i = candidate.item;
    if (frustum && !frame::intersects(*frustum, frame.draws[i].world_bounds)) continue;
    const PreparedDraw* draw = &prepared[i];
    const RenderPipeline* pipeline = &lit.prepare(candidate.culling, draw->variant);
    const std::vector<MeshCluster>& clusters = *candidate.clusters;
    const auto faces_probe = [&](size_t k) {
      return !candidate.first_facing || items.cluster_facing[*candidate.first_facing + k] != 0;
    };
    if (!cull_clusters || clusters.size() <= 1 || (!frustum && !candidate.first_facing)) {
      if (clusters.size() == 1 && !faces_probe(0)) continue;
      list.push_back({.key = candidate.key, .item = i, .first_index = candidate.first_index,
                      .index_count = candidate.index_count, .pipeline = pipeline, .draw = draw});
      continue;
    }
    for (size_t k = 0; k < clusters.size(); ++k) {  // runs of visible clusters become one draw each
      const MeshCluster& c = clusters[k];
      if (frustum && !frame::intersects(*frustum, items.cluster_boxes[candidate.first_box + k])) continue;
      if (!faces_probe(k)) continue;
      if (!list.empty() && list.back().item == i && list.back().first_index + list.back().index_count == c.first_index)
        list.back().index_count += c.index_count;
      else
        list.push_back({.key = candidate.key, .item = i, .first_index = c.first_index, .index_count = c.index_count,
                        .pipeline = pipeline, .draw = draw});
    }
  }
  if (frame.environment)
    list.push_back({.key = encode_sort_key({.pass = uint32_t(ForwardPass::Background),
                                            .pipeline = pipeline_key(ForwardPipeline::Background)}),
                    .item = DrawCommand::kBackgroundItem, .pipeline = &background});
  sort_draw_list(list, options.sort);
}

}  // namespace


void ProbePasses::render_faces(CommandEncoder& encoder, const frame::FrameData& frame, const std::vector<PreparedDraw>& prepared,
                               FrameBindings& bindings, BatchBuffers* batch, int p, ProbeResources& res, uint32_t faces,
                               const RenderOptions& options, const std::string& where, ProbeReport& report) {
  const frame::ProbeData& probe = frame.probes[size_t(p)];
  const uint32_t face_count = res.direct ? frame::kDualParaboloidProbeFaces : frame::kCubeProbeFaces;
  // Only when it renders: an unchanged probe costs no walk over the scene.
  const ProbeItems& items = scratch_->items;
  // Cube faces only: a direct paraboloid's warp needs the full tessellation (mesh_lods.h).
  const float texel_angle = options.probe_lod && !res.direct ? probe_texel_angle(res.size) : 0.0f;
  items_in_range(frame, prepared, p, face_count, options.probe_culling, options.probe_cones, texel_angle, scratch_->items);
  report.triangles_in_range += items.triangles;
  const FrameUniforms u = probe_views(frame, probe, where);
  queue_.write_buffer(res.frame_buffer, 0, std::as_bytes(std::span(&u, 1)));
  const std::string label = probe_label(probe.name);
  if (res.frame_group_generation != bindings.generation()) {
    res.frame_group = bindings.make_group(frame, res.frame_buffer, label + " frame");
    res.frame_group_generation = bindings.generation();
  }

  // One pass into `layer` of `target` (-1 with a view mask: every layer).
  auto record_pass = [&](const std::string& pass_label, PassKind kind, const Texture& target, int layer,
                         uint32_t view_mask, glm::ivec4 view, const frame::Frustum* frustum) {
    Pipelines::Pair& pipes = pipeline(kind, batch != nullptr);
    std::vector<DrawCommand>& list = scratch_->face_list;
    queue_face(frame, prepared, items, pipes.lit, pipes.background, frustum, options, list);
    FrameStats stats;
    RenderPass pass = encoder.begin_render_pass(
        {.label = pass_label,
         .color_attachments = {{.view = attachment_view(target, layer), .clear_value = options.probe_clear}},
         .depth_stencil_attachment = RenderPassDepthStencilAttachment{.view = attachment_view(res.depth, layer)},
         .view_mask = view_mask});
    if (batch)
      record_batched(pass, list, res.frame_group, view, *batch, stats);
    else
      record_draws(pass, frame, list, res.frame_group, view, stats);
    report.triangles_submitted += stats.triangles * (view_mask ? uint64_t(std::popcount(view_mask)) : 1u);
    ++report.passes;
  };

  if (res.direct) {
    for (int layer = 0; layer < int(frame::kDualParaboloidProbeFaces); ++layer) {
      if (!(faces & (1u << layer))) continue;
      const frame::Frustum half = paraboloid_half(probe.position, layer);
      record_pass(label + " paraboloid " + std::to_string(layer),
                  layer == 0 ? PassKind::ParaboloidFront : PassKind::ParaboloidBack, res.map, layer, 0, {0, layer, 0, 0},
                  options.probe_culling ? &half : nullptr);
    }
  } else if (options.probe_faces == ProbeFaces::Multiview && faces == 0x3Fu) {
    record_pass(label + " multiview", PassKind::Multiview, res.cube, -1, 0x3F, glm::ivec4(0), nullptr);
  } else {
    for (uint32_t f = 0; f < frame::kCubeProbeFaces; ++f) {
      if (!(faces & (1u << f))) continue;
      const frame::Frustum frustum = frame::frustum_from_view_projection(u.view_proj[f]);
      record_pass(label + " face " + std::to_string(f), PassKind::Face, res.cube, int(f), 0, {int(f), -1, 0, 0},
                  options.probe_culling ? &frustum : nullptr);
    }
  }
  report.faces_rendered = uint32_t(std::popcount(faces));
}

// Conversion: after any face update, and for hemispherical maps whenever the camera turned (the
// map lives in eye space, so it is rebuilt for each camera view); then the lookup's uniforms.
void ProbePasses::convert(CommandEncoder& encoder, const frame::FrameData& frame, int p,
                          ProbeResources& res, uint32_t faces, uint32_t levels_read, ProbeReport& report) {
  const frame::ProbeData& probe = frame.probes[size_t(p)];
  const glm::mat3 view_rotation = world_from_eye(frame);
  const bool hemispherical = probe.probe.mapping == envmap::Mapping::Hemispherical;
  const bool turned = hemispherical && res.schedule.ever_rendered && res.converted_for_view != view_rotation;
  if (faces == 0 && !turned) return;
  const glm::mat3 world_from_map = hemispherical ? view_rotation : glm::mat3(1.0f);
  // The cube's box mips serve the conversion; a cube probe's own levels are the prefilter's.
  if (res.cube && res.map != res.cube && faces != 0) pipelines().mips.build(encoder, res.cube);
  if (res.cube && res.map != res.cube) pipelines().converter.convert(encoder, res.cube, res.map, probe.probe.mapping, world_from_map);
  prefilter(encoder, res, levels_read);
  res.converted_for_view = view_rotation;
  report.converted = true;
  const ProbeLookupUniforms lookup = pack_probe_lookup(probe, glm::transpose(world_from_map), res.map.mip_level_count());
  queue_.write_buffer(res.lookup_buffer, 0, std::as_bytes(std::span(&lookup, 1)));
}

// The levels that the frame's rough readers of probe p read. A metallic-roughness texture scales
// the factor by its G per pixel, so such a reader reads every level up to its factor's; without a
// factor (0) it reads none.
namespace {

uint32_t prefilter_levels_of_readers(const frame::FrameData& frame, int p, uint32_t levels) {
  uint32_t read = 0;
  for (const frame::DrawItem& d : frame.draws) {
    if (!d.reads_probe(p) || !d.reflective || d.reflective->reflectivity <= 0.0f) continue;
    const uint32_t at_factor = prefilter_levels_read(d.material.roughness_factor, levels);
    read |= d.material.metallic_roughness_texture.present() ? levels_up_to(at_factor) : at_factor;
  }
  return read;
}

}  // namespace

void ProbePasses::prefilter(CommandEncoder& encoder, ProbeResources& res, uint32_t levels_read) {
  // The lobe passes cost far more than the probe's faces on lavapipe: only the levels that the
  // frame's rough readers of the probe read are filtered (filter_new_readers adds a level on the
  // first frame one reads it). Its mirrors' pyramid is built either way.
  pipelines().filter.filter(encoder, res.map, res.filter_pyramid, res.mapping,
                            levels_read ? ProbeFilter::Levels::Prefiltered : ProbeFilter::Levels::PyramidOnly, levels_read);
  res.filtered_levels = levels_read;
}

void ProbePasses::filter_new_readers(CommandEncoder& encoder, ProbeResources& res, uint32_t levels_read) {
  // A probe that does not update this frame may still gain rough readers (a mirror moved into its
  // influence box, a roughness edit): their levels are filtered now, from the pyramid of the
  // level 0 it holds.
  if (!res.schedule.ever_rendered) return;
  const uint32_t missing = levels_read & ~res.filtered_levels;
  if (missing == 0) return;
  pipelines().filter.filter(encoder, res.map, res.filter_pyramid, res.mapping, ProbeFilter::Levels::FromPyramid, missing);
  res.filtered_levels |= missing;
}

void ProbePasses::upload_traced(CommandEncoder& encoder, const frame::FrameData& frame, int p, ProbeResources& res,
                                ProbeTexelSource& source, uint32_t levels_read, ProbeReport& report) {
  const frame::ProbeData& probe = frame.probes[size_t(p)];
  const auto start = std::chrono::steady_clock::now();
  const envmap::EnvMap& map = source.probe_map(frame, size_t(p));
  report.tracer_update = source.last_scene_update();
  for (size_t layer = 0; layer < map.layers.size(); ++layer) {
    const Image& image = map.layers[layer];
    const std::vector<uint16_t> texels = rgba16f_texels(image);
    queue_.write_texture({.texture = res.map, .origin = {0, 0, uint32_t(layer)}}, std::as_bytes(std::span(texels)), {},
                         {uint32_t(image.width), uint32_t(image.height), 1});
  }
  report.trace_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  prefilter(encoder, res, levels_read);
  report.traced = report.converted = true;
  res.converted_for_view = world_from_eye(frame);
  const ProbeLookupUniforms lookup = pack_probe_lookup(probe, map.world_to_map, res.map.mip_level_count());
  queue_.write_buffer(res.lookup_buffer, 0, std::as_bytes(std::span(&lookup, 1)));
}

bool ProbePasses::warps_directly(const frame::FrameData& frame, int p, const RenderOptions& options, ProbeReport& report) {
  const frame::ProbeData& probe = frame.probes[size_t(p)];
  const ParaboloidMethod method = paraboloid_method_of(probe.probe, options.paraboloid);
  if (method == ParaboloidMethod::FromCube) return false;
  const auto check = warp_checks_.try_emplace(probe.name).first;
  report.paraboloid_bound = check->second.bound(frame, p);
  return method == ParaboloidMethod::DirectAlways || report.paraboloid_bound->direct();
}

std::vector<ProbeReport> ProbePasses::update(CommandEncoder& encoder, const frame::FrameData& frame,
                                             const std::vector<PreparedDraw>& prepared, const std::vector<bool>& used,
                                             FrameBindings& bindings, BatchBuffers* batch,
                                             const RenderOptions& options, const std::string& where) {
  std::vector<ProbeReport> reports;
  // Not a probe, but made the same way: only when a rough surface without a probe reads it.
  prefiltered_environment_ =
      options.prefilter_environment
          ? environment_reflection_.update(encoder, frame, [this]() -> ProbeFilter& { return pipelines().filter; })
          : nullptr;
  if (frame.probes.empty()) return reports;  // no probes, no probe work at all
  for (int p = 0; p < int(frame.probes.size()); ++p) {
    const frame::ProbeData& probe = frame.probes[size_t(p)];
    ProbeReport& report = reports.emplace_back();
    report.first_pass = encoder.passes_recorded();  // its passes are the ones recorded from here on
    report.name = probe.name;
    report.mapping = probe.probe.mapping;
    report.size = probe.probe.size;
    if (!used[size_t(p)]) continue;  // nothing visible reads it: not even its textures are made
    report.paraboloid_direct = warps_directly(frame, p, options, report);
    ProbeResources& res = resources(encoder, probe, report.paraboloid_direct, options);
    report.memory_bytes = res.memory_bytes;
    const uint32_t levels_read = prefilter_levels_of_readers(frame, p, res.map.mip_level_count());
    if (res.traced) {
      // Any face due is the whole map: the tracer bakes every texel at once. A hemispherical map
      // lives in eye space and is baked again whenever the camera turned.
      const uint32_t faces = frame::plan_probe_update(frame, p, frame::kCubeProbeFaces, true, res.schedule);
      const bool turned = probe.probe.mapping == envmap::Mapping::Hemispherical && res.converted_for_view != world_from_eye(frame);
      if (faces != 0 || turned) upload_traced(encoder, frame, p, res, *options.probe_texels, levels_read, report);
    } else {
      const uint32_t face_count = res.direct ? frame::kDualParaboloidProbeFaces : frame::kCubeProbeFaces;
      const uint32_t faces = frame::plan_probe_update(frame, p, face_count, true, res.schedule);
      if (faces != 0) render_faces(encoder, frame, prepared, bindings, batch, p, res, faces, options, where, report);
      convert(encoder, frame, p, res, faces, levels_read, report);
    }
    filter_new_readers(encoder, res, levels_read);
  }
  for (size_t i = 0; i < reports.size(); ++i)
    reports[i].pass_end = i + 1 < reports.size() ? reports[i + 1].first_pass : encoder.passes_recorded();
  // Probes no longer in the scene (despawned, renamed) give their textures back.
  auto gone = [&](const auto& entry) {
    return std::none_of(frame.probes.begin(), frame.probes.end(), [&](const frame::ProbeData& p) { return p.name == entry.first; });
  };
  std::erase_if(probes_, gone);
  std::erase_if(warp_checks_, gone);
  return reports;
}

std::optional<envmap::EnvMap> ProbePasses::read(const std::string& name) const {
  const auto it = probes_.find(name);
  if (it == probes_.end() || !it->second.schedule.ever_rendered) return std::nullopt;
  const ProbeResources& res = it->second;
  envmap::EnvMap map = read_probe_map(queue_, res.map, res.mapping, res.size);
  if (res.converted_for_view && res.mapping == envmap::Mapping::Hemispherical)
    map.world_to_map = glm::transpose(*res.converted_for_view);
  return map;
}

}  // namespace specula::render
