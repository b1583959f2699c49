#pragma once
// The forward renderer: draws one FrameData (frame/extract.h) with a depth and colour pass.
//
//   render::ForwardRenderer renderer(device, queue);
//   render::RenderedFrame image = renderer.render(frame, {.sort = render::SortMode::State});
//
// One frame is one readable chain (Bevy's habit), each stage one function called from render():
// prepare (GPU copies of new assets, materials, pipeline variants, the frame uniforms; each item
// resolved) -> queue (cull each item once against the camera frustum, sort keys, sort) -> probes
// (the probes a visible mirror reads) -> record (walk the list, bind only what changed, draw) ->
// submit and read back. GPU resources persist across frames; each asset is uploaded once.
// Target: RGBA8UnormSrgb (the shader writes tone-mapped linear colour; the target applies the
// sRGB curve), Depth32Float. docs/rendering.md has the details.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "envmap/env_map.h"
#include "frame/face_culling.h"
#include "frame/frame_data.h"
#include "frame/paraboloid_warp.h"
#include "gpu/device.h"
#include "gpu/pass_counters.h"
#include "gpu/queue.h"
#include "render/batching.h"
#include "render/probe_texel_source.h"
#include "render/texture_compression.h"
#include "render/draw_list.h"
#include "render/shader_variant.h"

namespace specula::render {

// How cube probe faces are rendered (docs/probes.md).
enum class ProbeFaces {
  PerFace,    // one pass per face, each culled against its own frustum (and mesh clusters)
  Multiview,  // all six faces in one multiview pass; culled only by the probe's far distance
};
// How dual-paraboloid probes are made (docs/probes.md).
enum class ParaboloidMethod {
  Direct,        // the warp below while its error bound (frame/paraboloid_warp.h) allows, else FromCube
  DirectAlways,  // two passes with the vertex warp of shaders/forward/probe_paraboloid.glsl, whatever its error
  FromCube,      // render the cube, then convert it on the GPU (as every other mapping is)
};

// How this probe's dual-paraboloid map is made: the scene file's "render" ("direct": the warp
// whatever its error, as asked; "from_cube" and "traced": no warp), or the options' method when
// it says nothing. FromCube for every other mapping.
ParaboloidMethod paraboloid_method_of(const scene::EnvironmentProbe& probe, ParaboloidMethod option);

// The stages of ForwardRenderer::render, in the order it runs them (docs/architecture.md).
enum class FrameStage { Prepare, Queue, Probes, Record, Submit };

// Told when each stage of a frame begins and ends, on the rendering thread: how a profiler or a
// test sees inside one frame (tests/render/record_allocation_test.cpp counts heap allocations).
class FrameStageObserver {
 public:
  virtual ~FrameStageObserver() = default;
  virtual void begin(FrameStage stage) = 0;
  virtual void end(FrameStage stage) = 0;
};

struct RenderOptions {
  // Samples per pixel of the camera's pass (1 or 4): its colour and depth targets, its pipelines
  // (surfaces and sky); 4 resolves (averages) into the output. Probe passes take 1 sample.
  uint32_t msaa = 1;
  SortMode sort = SortMode::State;
  MaterialBinding materials = MaterialBinding::PerMaterial;  // Atlas: batched draws (batching.h)
  AtlasSettings atlas;                                       // the pages of MaterialBinding::Atlas
  bool frustum_culling = true;
  ProbeFaces probe_faces = ProbeFaces::PerFace;
  bool probe_culling = true;   // false: every item in range goes to every face (the 6.0 baseline)
  // With probe_culling, cube probes also drop the clusters of single-sided items whose every
  // triangle faces away from the probe (their normal cones, mesh_clusters.h): what back-face
  // culling would discard anyway, so the maps do not change.
  bool probe_cones = true;
  // Probe passes draw each item at the coarsest level of detail its probe cannot tell apart
  // (mesh_lods.h); false: full detail, as the camera's pass always draws.
  bool probe_lod = true;
  ParaboloidMethod paraboloid = ParaboloidMethod::Direct;
  // Makes the maps of probes with "render": "traced" (profile/traced_probes.h); null: they are
  // rasterized from their cube instead, and their reports say traced = false.
  ProbeTexelSource* probe_texels = nullptr;
  // What probe texels no draw covers hold (tests clear them to a sentinel to count them).
  gpu::Color probe_clear = {0, 0, 0, 1};
  // Benchmarks only: update every probe as its policy says, even one no visible mirror reads.
  bool update_unused_probes = false;
  // Rough mirrors without a probe read the environment prefiltered (render/environment_reflection.h);
  // false: its level 0 along the mirror direction, unfiltered (the baseline tests measure against).
  bool prefilter_environment = true;
  // Surface pipelines specialized per material feature set and the frame's light and projector
  // counts (shader_variant.h); false: one uber-shader that reads them from uniforms (same images).
  bool shader_variants = true;
  bool read_back = true;       // false: leave RenderedFrame::rgba empty (profiling)
  std::string label = "frame";  // names the scene in errors
  FrameStageObserver* stage_observer = nullptr;
};

struct FrameStats {
  uint32_t draw_items = 0;  // in the FrameData
  uint32_t culled = 0;      // dropped by frustum culling
  uint32_t drawn = 0;       // draw calls of surfaces (the background is one more)
  uint64_t triangles = 0;   // of the drawn surfaces
  uint32_t materials = 0;   // distinct material bind groups prepared so far
  double cpu_prepare_ms = 0.0;  // prepare: uploads, materials, pipelines, uniforms; each draw resolved
  double cpu_queue_ms = 0.0;    // queue: the camera's culling, sort keys and sorting
  double cpu_probes_ms = 0.0;   // probes: their faces culled, queued and recorded; conversions, mips
  double cpu_record_ms = 0.0;   // record: the main pass, and finishing the command buffer
  uint32_t atlas_pages = 0;     // MaterialBinding::Atlas: pages, and their bytes (every level)
  uint64_t atlas_bytes = 0;
  uint64_t atlas_texture_bytes = 0;  // ... what its textures take as separate textures
  uint64_t texture_bytes = 0;   // every level of every glTF texture uploaded so far (compressed or RGBA8)
  uint32_t surface_pipelines = 0;  // surface pipeline variants made so far (camera and probe passes)
};

// The sort mode and material binding of a batching strategy (batching.h).
void apply_batching(Batching batching, RenderOptions& options);

// "probe 'NAME'": how the passes and textures of a probe are labelled (pass reports, errors).
std::string probe_label(const std::string& name);

// What one probe's update did this frame (docs/probes.md).
struct ProbeReport {
  std::string name;
  envmap::Mapping mapping = envmap::Mapping::Cube;
  int size = 0;
  uint32_t faces_rendered = 0;        // cube faces (or paraboloid halves) rendered this frame
  uint32_t passes = 0;                // render passes recorded for them
  bool converted = false;             // the map was rebuilt from the cube (or its mips) this frame
  bool traced = false;                // its texels came from RenderOptions::probe_texels this frame
  double trace_ms = 0.0;              // CPU time making them (the tracer's), the upload's included
  SceneUpdate tracer_update;          // ... of which what the source did to its scene first (a refit...)
  uint64_t triangles_submitted = 0;   // summed over the faces rendered (x6 views in multiview)
  uint64_t triangles_in_range = 0;    // full-detail triangles of the items within far, its readers excluded
                                      // (counted on frames that render faces; 0 otherwise)
  uint64_t memory_bytes = 0;          // its textures: map, cube, depth, all levels
  // Dual-paraboloid: made by the direct warp (else converted from the cube), and the warp's error
  // bound that chose, where the method asked for it (Direct, DirectAlways; computed every frame
  // the probe is used, from its cache when nothing it sees moved).
  bool paraboloid_direct = false;
  std::optional<frame::ParaboloidWarpBound> paraboloid_bound;
  double gpu_ms = 0.0;                // GPU time of its passes (clears, render, conversion, mips)
  double render_gpu_ms = 0.0;         // ... of its render passes alone (faces, and a new texture's clears)
  size_t first_pass = 0, pass_end = 0;  // its passes: RenderedFrame::passes[first_pass, pass_end)
};

struct RenderedFrame {
  uint32_t width = 0, height = 0;
  std::vector<std::byte> rgba;          // sRGB-encoded RGBA8, top row first
  std::vector<gpu::PassReport> passes;  // probe passes (if any) then the main pass, with counters and GPU time
  std::vector<ProbeReport> probes;      // one per probe of the frame, in FrameData order
  FrameStats stats;
};

// The kinds of forward pipeline, in the order they are drawn.
enum class ForwardPipeline : uint32_t { Lit = 0, Reflective = 1, Background = 2 };
// The sort-key pipeline id (the 10-bit field of sort_key.h) of a kind in one of its face-culling
// variants (frame/face_culling.h) and shader variants (its material's features, shader_variant.h),
// so draws group by kind first and the draws of one pipeline stay together. Every draw of a frame
// shares the frame's light and projector counts, and an unspecialized frame's features are unused.
inline uint32_t pipeline_key(ForwardPipeline kind, uint32_t culling = 0, uint32_t material_features = 0) {
  return (uint32_t(kind) * frame::kFaceCullingVariants + culling) << kMaterialFeatureBits | material_features;
}
// Sort-key passes: surfaces first, then the background behind them.
enum class ForwardPass : uint32_t { Opaque = 0, Background = 1 };

// One surface pipeline a renderer made (ForwardRenderer::surface_variants).
struct SurfaceVariant {
  std::string pipelines;  // which: "camera lit", "camera reflective" (x4 with MSAA), "probe face"...
  frame::FaceCulling culling;
  ShaderVariant variant;
};

class ForwardRenderer {
 public:
  // `textures`: how glTF textures are compressed when first prepared (texture_compression.h).
  ForwardRenderer(const gpu::Device& device, gpu::Queue& queue, TextureCompressionOptions textures = {});
  ~ForwardRenderer();
  ForwardRenderer(const ForwardRenderer&) = delete;
  ForwardRenderer& operator=(const ForwardRenderer&) = delete;

  RenderedFrame render(const frame::FrameData& frame, const RenderOptions& options = {});
  // Level 0 of what surfaces read for probe `name` (linear RGB; for hemispherical maps
  // world_to_map is the eye frame it was last converted for); nullopt when it was never updated.
  // Blocking: a read-back.
  std::optional<envmap::EnvMap> read_probe(const std::string& name) const;
  // The colour target of the last frame (RGBA8UnormSrgb, the camera's size), for a caller that
  // shows it without a read-back (`specula view` draws it into a window); empty before one.
  const gpu::Texture& color_target() const;
  // Every surface pipeline made so far, each kind's in key order.
  std::vector<SurfaceVariant> surface_variants() const;
  // What texture compression did so far: textures encoded or read from the cache, and its time.
  const TextureCompressionStats& texture_compression() const;
  // The same for the atlas pages of batched frames (MaterialBinding::Atlas).
  const TextureCompressionStats& atlas_compression() const;

 private:
  struct Resources;
  std::unique_ptr<Resources> r_;
};

}  // namespace specula::render
