#pragma once
// A probe map made on the CPU instead of by the probe passes: "render": "traced"
// (docs/probes.md, "Traced probes"). The ray tracer makes it, and render does not link the tracer
// (they are peers, docs/architecture.md), so a command that traces probes hands the renderer an
// implementation (profile/traced_probes.h) through RenderOptions::probe_texels.
#include <cstddef>

#include "envmap/env_map.h"
#include "frame/frame_data.h"

namespace specula::render {

class ProbeTexelSource {
 public:
  virtual ~ProbeTexelSource() = default;
  // The map of frame.probes[probe] in that probe's mapping and size: linear RGB radiance, with
  // world_to_map set (hemispherical maps live in the camera's eye space). Valid until the next call.
  virtual const envmap::EnvMap& probe_map(const frame::FrameData& frame, size_t probe) = 0;
};

}  // namespace specula::render
