#pragma once
// A probe map made on the CPU instead of by the probe passes: "render": "traced"
// (docs/probes.md, "Traced probes"). The ray tracer makes it, and render does not link the tracer
// (they are peers, docs/architecture.md), so a command that traces probes hands the renderer an
// implementation (profile/traced_probes.h) through RenderOptions::probe_texels.
#include <cstddef>

#include "envmap/env_map.h"
#include "frame/frame_data.h"

namespace specula::render {

// What one probe_map call did to the source's scene before baking: nothing (Kept: the frame's
// scene was the one it had), its first build, a refit in place (the objects moved, the same draws)
// or a rebuild from scratch (what is drawn changed); and how long that took.
struct SceneUpdate {
  enum class Kind { Kept, Built, Refit, Rebuilt };
  Kind kind = Kind::Kept;
  double milliseconds = 0.0;
};

// "kept", "built", "refit", "rebuilt": the names `profile --json` reports.
inline const char* scene_update_name(SceneUpdate::Kind kind) {
  constexpr const char* kNames[] = {"kept", "built", "refit", "rebuilt"};
  return kNames[int(kind)];
}

class ProbeTexelSource {
 public:
  virtual ~ProbeTexelSource() = default;
  // The map of frame.probes[probe] in that probe's mapping and size: linear RGB radiance, with
  // world_to_map set (hemispherical maps live in the camera's eye space). Valid until the next call.
  virtual const envmap::EnvMap& probe_map(const frame::FrameData& frame, size_t probe) = 0;
  // What the last probe_map call did to the scene it traces.
  virtual SceneUpdate last_scene_update() const { return {}; }
};

}  // namespace specula::render
