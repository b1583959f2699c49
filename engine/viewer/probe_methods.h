#pragma once
// What the viewer's frames get for their probes: the panel's edits (probe_edits.h) as
// frame::ProbeOverride, and for a probe with a quality budget the method `specula render` would
// choose (profile/probe_calibration.h: measured once, then read from its cache), with the reason
// the panel shows. Recomputed at each load and after each edit; the edits are kept by probe name.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "frame/frame_data.h"
#include "frame/probe_override.h"
#include "gpu/device.h"
#include "gpu/queue.h"
#include "profile/probe_calibration.h"
#include "viewer/probe_edits.h"

namespace specula::viewer {

class ProbeMethods {
 public:
  // `calibration` says how budgets are measured (frame, size, cache, --no-calibrate...).
  explicit ProbeMethods(profile::CalibrationOptions calibration) : calibration_(std::move(calibration)) {}

  // Recomputes the overrides for `file_probes`, the probes of a frame as the file says them (before
  // any override). Edits of probes the scene no longer has are dropped. `scene_file` is empty for
  // a glTF model's default scene: it has no file to measure a budget on. Throws
  // std::invalid_argument naming the probe for an edit the scene file would refuse, InputError
  // for a bad scene.
  void update(const gpu::Device& device, gpu::Queue& queue, const std::vector<frame::ProbeData>& file_probes,
              const std::filesystem::path& scene_file);

  const std::vector<frame::ProbeOverride>& overrides() const { return overrides_; }
  // The edit of a probe (created empty on first use).
  ProbeEdit& edit(const std::string& probe) { return edits_[probe]; }
  // The probe as the file says with its edit over it; nullptr for a probe the scene lacks.
  const scene::EnvironmentProbe* edited(const std::string& probe) const;
  // The budget's choice for a probe; nullptr where it has no budget.
  const profile::ProbeChoice* choice(const std::string& probe) const;
  // Why a budgeted probe could not be chosen for (a glTF model's default scene); empty otherwise.
  const std::string& budget_note() const { return budget_note_; }

 private:
  profile::CalibrationOptions calibration_;
  std::map<std::string, ProbeEdit> edits_;
  std::map<std::string, scene::EnvironmentProbe> edited_;
  std::vector<profile::ProbeChoice> choices_;
  std::vector<frame::ProbeOverride> overrides_;
  std::string budget_note_;
};

}  // namespace specula::viewer
