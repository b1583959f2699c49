#include "viewer/probe_methods.h"

#include <fmt/format.h>

#include <stdexcept>

namespace specula::viewer {

const scene::EnvironmentProbe* ProbeMethods::edited(const std::string& probe) const {
  const auto it = edited_.find(probe);
  return it == edited_.end() ? nullptr : &it->second;
}

const profile::ProbeChoice* ProbeMethods::choice(const std::string& probe) const {
  for (const profile::ProbeChoice& c : choices_)
    if (c.probe == probe) return &c;
  return nullptr;
}

void ProbeMethods::update(const gpu::Device& device, gpu::Queue& queue, const std::vector<frame::ProbeData>& file_probes,
                          const std::filesystem::path& scene_file) {
  std::map<std::string, ProbeEdit> kept;
  std::map<std::string, scene::EnvironmentProbe> edited;
  std::vector<frame::ProbeOverride> overrides;
  profile::CalibrationOptions calibration = calibration_;
  bool budgets = false;
  for (const frame::ProbeData& p : file_probes) {
    const auto it = edits_.find(p.name);
    const ProbeEdit edit = it == edits_.end() ? ProbeEdit{} : it->second;
    if (!edit.empty()) kept[p.name] = edit;
    scene::EnvironmentProbe probe;
    try {
      probe = edited_probe(p.probe, edit);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("probe '{}': {}", p.name, e.what()));
    }
    edited[p.name] = probe;
    if (probe.quality) {
      budgets = true;
      calibration.probe_edits[p.name] = probe;
    } else if (!edit.empty()) {
      overrides.push_back(override_of(p.name, probe, edit));
    }
  }
  std::vector<profile::ProbeChoice> choices;
  budget_note_.clear();
  if (budgets && scene_file.empty()) {
    budget_note_ = "budgets are measured on a scene file: save this model's scene as one to use them";
  } else if (budgets) {
    choices = profile::choose_probe_methods(device, queue, scene_file, calibration);
    for (const profile::ProbeChoice& c : choices) {
      frame::ProbeOverride o = c.method;
      if (const auto it = kept.find(c.probe); it != kept.end() && it->second.update) o.update = it->second.update;
      overrides.push_back(o);
      fmt::print(stderr, "view: probe '{}': budget {} dB: {} ({})\n", c.probe, c.budget_db, c.reason, profile::to_string(c.source));
    }
  }
  edits_ = std::move(kept);
  edited_ = std::move(edited);
  choices_ = std::move(choices);
  overrides_ = std::move(overrides);
}

}  // namespace specula::viewer
