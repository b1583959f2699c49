#pragma once
// The panel's controls for the selected probe: its mapping, size, update policy, parallax, how its
// map is made and its quality budget, with the budget's choice and reason. A control that changes
// returns the change as `probe-set` writes it (KEY VALUE), so the panel and --input scripts edit
// through one path (probe_edits.h).
#include <optional>
#include <string>
#include <utility>

#include "frame/frame_data.h"
#include "viewer/probe_methods.h"

namespace specula::viewer {

using ProbeSetting = std::pair<std::string, std::string>;  // KEY, VALUE

std::optional<ProbeSetting> draw_probe_controls(const frame::FrameData& frame, int probe, const ProbeMethods& methods);

}  // namespace specula::viewer
