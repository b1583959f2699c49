#pragma once
// A probe method set from outside the scene file: the choice an accuracy budget made
// (profile/probe_calibration.h) or the method `specula evaluate` measures. Applied to each frame
// after extraction, so the scene's world keeps what its file says.
#include <optional>
#include <span>
#include <string>

#include "envmap/mapping.h"
#include "frame/frame_data.h"
#include "scene/probe.h"

namespace specula::frame {

struct ProbeOverride {
  std::string probe;  // the probe's name; empty: every probe of the frame
  envmap::Mapping mapping = envmap::Mapping::Cube;
  int size = 256;
  scene::ProbeRender render = scene::ProbeRender::Default;
  std::optional<scene::ProbeUpdatePolicy> update;  // empty: as the scene says
  // The box parallax of every mirror that reads the probe; on only where the probe has a parallax
  // box. Empty: as each mirror's material says.
  std::optional<bool> parallax;
};

// Applies each override to the probes it names and to the mirrors that read them; an override
// naming no probe of the frame changes nothing.
void apply_probe_overrides(FrameData& frame, std::span<const ProbeOverride> overrides);

}  // namespace specula::frame
