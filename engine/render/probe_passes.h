#pragma once
// The probes stage of a frame (docs/probes.md): each probe a visible mirror reads gets its
// textures on first use, renders the faces its update policy asks for (each face's list culled
// and queued from the prepared draws, then recorded), and is converted to its mapping and its
// mips rebuilt on the GPU. The lookup groups mirrors bind come from here.
#include <glm/glm.hpp>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "envmap/env_map.h"
#include "frame/frame_data.h"
#include "frame/paraboloid_warp.h"
#include "frame/probe_schedule.h"
#include "gpu/command_encoder.h"
#include "gpu/device.h"
#include "gpu/queue.h"
#include "render/batch_buffers.h"
#include "render/environment_reflection.h"
#include "render/forward_layouts.h"
#include "render/forward_renderer.h"
#include "render/frame_bindings.h"
#include "render/prepared_draw.h"
#include "render/probe_conversion.h"
#include "render/probe_filter.h"
#include "render/probe_mips.h"
#include "render/surface_pipelines.h"

namespace specula::render {

// One probe's textures and bookkeeping, kept across frames while its mapping and size stay.
struct ProbeResources {
  envmap::Mapping mapping = envmap::Mapping::Cube;
  int size = 0;
  bool direct = false;      // dual-paraboloid rendered directly (two warped passes), no cube
  bool traced = false;      // texels from RenderOptions::probe_texels: no cube, no depth, no passes
  gpu::Texture cube;        // the rendered faces (absent when direct)
  gpu::Texture map;         // what surfaces read: the cube itself, or the converted/direct map;
                            // level 0 the radiance, levels 1.. prefiltered per roughness (probe_filter.h)
  gpu::Texture filter_pyramid;  // map's level 0 and its box mips (probe_filter.h): cube mirrors minify through it
  gpu::Texture depth;       // one layer per face (or paraboloid half)
  gpu::Buffer frame_buffer; // the probe passes' views
  gpu::BindGroup frame_group;         // set 0 of its passes, over frame_buffer
  uint64_t frame_group_generation = 0;  // FrameBindings::generation() it was made at
  gpu::Buffer lookup_buffer;
  gpu::BindGroup lookup_group;
  frame::ProbeUpdateState schedule;
  std::optional<glm::mat3> converted_for_view;  // hemispherical: camera rotation of the last conversion
  uint32_t filtered_levels = 0;  // the levels 1.. prefiltered since level 0 last changed (bit k: level k)
  uint64_t memory_bytes = 0;
};

class ProbePasses {
 public:
  ProbePasses(const gpu::Device& device, gpu::Queue& queue, ForwardLayouts layouts);
  ~ProbePasses();
  // Its pipelines' make functions point back at it.
  ProbePasses(const ProbePasses&) = delete;
  ProbePasses& operator=(const ProbePasses&) = delete;

  // Records the updates of the probes that `used` marks (per FrameData::probes), before the
  // camera's pass; one report per probe of the frame. `prepared` holds one entry per draw item.
  // `batch`: the batched frame's buffers (MaterialBinding::Atlas), else null.
  std::vector<ProbeReport> update(gpu::CommandEncoder& encoder, const frame::FrameData& frame,
                                  const std::vector<PreparedDraw>& prepared, const std::vector<bool>& used,
                                  FrameBindings& bindings, BatchBuffers* batch, const RenderOptions& options,
                                  const std::string& where);
  // What a mirror reading probe `probe` (an index of frame.probes; -1: none) binds at set 2: the
  // probe's lookup group, or the distant environment's while the probe has no textures (-1: the
  // prefiltered environment's once a rough surface has read it, unless the options turned it
  // off). At set 3, for the probe it blends in, any group but a probe's (mode.x 1) means none.
  const gpu::BindGroup& lookup_group(const frame::FrameData& frame, int probe) const;
  // Appends the surface pipelines its passes made so far (ForwardRenderer::surface_variants).
  void surface_variants(std::vector<SurfaceVariant>& out) const;
  size_t surface_pipeline_count() const;
  // ForwardRenderer::read_probe.
  std::optional<envmap::EnvMap> read(const std::string& name) const;

 private:
  // After level 0 of res.map changed: its mirrors' pyramid, and the levels `levels_read` (the
  // frame's rough readers', prefilter_levels_read) prefiltered from it (probe_filter.h).
  void prefilter(gpu::CommandEncoder& encoder, ProbeResources& res, uint32_t levels_read);
  // On any frame: those of `levels_read` not filtered since level 0 last changed.
  void filter_new_readers(gpu::CommandEncoder& encoder, ProbeResources& res, uint32_t levels_read);
  // A traced probe's map from `source`, uploaded; its mips and lookup.
  void upload_traced(gpu::CommandEncoder& encoder, const frame::FrameData& frame, int p, ProbeResources& res,
                     ProbeTexelSource& source, uint32_t levels_read, ProbeReport& report);
  // One face per pass; six faces in one pass; the direct dual-paraboloid halves.
  enum class PassKind { Face, Multiview, ParaboloidFront, ParaboloidBack };
  static constexpr size_t kPassKinds = 4;
  // Probe passes (linear RGBA16F targets), made on the first probe update only.
  struct Pipelines {
    struct Pair {
      SurfacePipelines lit;
      gpu::RenderPipeline background;
    };
    // Each kind, per-material or batched, is compiled on first use. Cube faces and the front
    // paraboloid half are mirror images of a camera's view (a cube map is left-handed), so their
    // front faces wind clockwise.
    std::array<std::optional<Pair>, 2 * kPassKinds> pairs;  // [kind * 2 + batched]
    ProbeConverter converter;
    ProbeMipBuilder mips;
    ProbeFilter filter;
  };
  Pipelines& pipelines();  // made on first use
  Pipelines::Pair& pipeline(PassKind kind, bool batched);
  // The faces `faces` (bits) of probe `p`: its items in range found once, then per face (or one
  // multiview pass) culled, queued and recorded.
  void render_faces(gpu::CommandEncoder& encoder, const frame::FrameData& frame, const std::vector<PreparedDraw>& prepared,
                    FrameBindings& bindings, BatchBuffers* batch, int p, ProbeResources& res, uint32_t faces,
                    const RenderOptions& options, const std::string& where, ProbeReport& report);
  void convert(gpu::CommandEncoder& encoder, const frame::FrameData& frame, int p, ProbeResources& res, uint32_t faces,
               uint32_t levels_read, ProbeReport& report);
  // The probe's resources, made (and their render targets cleared through `encoder`) when it is
  // first used or its mapping, size or method (`direct`: the dual-paraboloid warp) changed.
  ProbeResources& resources(gpu::CommandEncoder& encoder, const frame::ProbeData& probe, bool direct,
                            const RenderOptions& options);
  // Whether dual-paraboloid probe `p` is warped directly this frame, its bound in `report`.
  bool warps_directly(const frame::FrameData& frame, int p, const RenderOptions& options, ProbeReport& report);

  const gpu::Device& device_;
  gpu::Queue& queue_;
  ForwardLayouts layouts_;
  gpu::Sampler sampler_, wrap_sampler_;  // trilinear; wrap_sampler_ repeats in s for lat-long maps
  gpu::Texture empty_cube_, empty_layers_;  // bound where a probe has no such view
  gpu::Texture environment_brdf_;           // the split sum's E(n.v, roughness) (environment_brdf.h)
  gpu::BindGroup environment_lookup_;
  EnvironmentReflection environment_reflection_;
  const gpu::BindGroup* prefiltered_environment_ = nullptr;  // this frame's, when a rough surface reads it
  std::optional<Pipelines> pipelines_;
  std::map<std::string, ProbeResources> probes_;  // by probe name
  // The direct warp's error bound of each dual-paraboloid probe, kept apart from its resources,
  // which its outcome replaces.
  std::map<std::string, frame::ParaboloidWarpCheck> warp_checks_;
  // Lists reused by every update, so that a steady frame allocates nothing that grows with the scene.
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace specula::render
