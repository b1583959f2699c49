#pragma once
// The panel's edits of probes (docs/commands/view.md, "Probe edits"): each field the user set,
// kept by probe name over what the scene file says. They reach the frames as frame::ProbeOverride
// (the file is never rewritten), so a hot reload keeps them for every probe that still exists.
// `probe-set INDEX KEY VALUE` in an --input script writes the same fields as the panel.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "envmap/mapping.h"
#include "frame/probe_override.h"
#include "scene/probe.h"

namespace specula::viewer {

struct ProbeEdit {
  std::optional<envmap::Mapping> mapping;
  std::optional<int> size;
  std::optional<scene::ProbeUpdatePolicy> update;
  std::optional<scene::ProbeRender> render;
  std::optional<bool> parallax;      // the box parallax of the mirrors that read the probe
  std::optional<double> psnr_db;     // the quality budget; 0: no budget
  std::optional<bool> auto_mapping;  // "mapping": "auto" (under a budget)
  std::optional<bool> auto_size;     // "size": "auto" (under a budget)

  bool empty() const;
};

// The keys `probe-set` takes, in the order the docs list them, and them all for a message.
const std::vector<std::string_view>& probe_edit_keys();
bool is_probe_edit_key(std::string_view key);
std::string unknown_key_message(std::string_view key);  // "unknown probe key 'K' (mapping, size, ...)"

// Sets KEY from VALUE as a scene file would write it: mapping (a mapping name, or auto), size
// (1..4096, or auto), update (every_frame, once, on_change, time_sliced or time_sliced:N for N
// faces a frame), parallax (on, off), render (default, direct, from_cube, traced), psnr_db
// (0 < B <= 100, or none). Throws std::invalid_argument with a one-line reason.
void set_probe_field(ProbeEdit& edit, std::string_view key, std::string_view value);

// The probe as its file says with the edit over it. Throws std::invalid_argument for what the
// scene file refuses too ("render": "direct" on a map other than dual-paraboloid).
scene::EnvironmentProbe edited_probe(const scene::EnvironmentProbe& file, const ProbeEdit& edit);

// The override of an edited probe that has no budget: its method, the edit's update and parallax.
frame::ProbeOverride override_of(const std::string& name, const scene::EnvironmentProbe& edited, const ProbeEdit& edit);

}  // namespace specula::viewer
