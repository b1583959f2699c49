#include "viewer/probe_panel.h"

#include <imgui.h>

#include <fmt/format.h>

#include <vector>

#include "scene/scene_file_names.h"

namespace specula::viewer {
namespace {

// A combo of `names`; returns the one picked when it differs from `current`.
std::optional<std::string> combo(const char* label, const std::vector<std::string>& names, const std::string& current) {
  std::optional<std::string> picked;
  if (ImGui::BeginCombo(label, current.c_str())) {
    for (const std::string& n : names)
      if (ImGui::Selectable(n.c_str(), n == current) && n != current) picked = n;
    ImGui::EndCombo();
  }
  return picked;
}

template <size_t N>
std::vector<std::string> strings(const std::array<std::string_view, N>& names) {
  return {names.begin(), names.end()};
}

}  // namespace

std::optional<ProbeSetting> draw_probe_controls(const frame::FrameData& frame, int index, const ProbeMethods& methods) {
  if (index < 0 || size_t(index) >= frame.probes.size()) return std::nullopt;
  const frame::ProbeData& shown = frame.probes[size_t(index)];
  const scene::EnvironmentProbe& p = methods.edited(shown.name) ? *methods.edited(shown.name) : shown.probe;
  const bool budget = p.quality.has_value();
  std::optional<ProbeSetting> set;
  const auto pick = [&](const char* key, const std::optional<std::string>& value) {
    if (value) set = ProbeSetting{key, *value};
  };
  ImGui::PushItemWidth(150);

  std::vector<std::string> mappings(scene::mapping_names_table().begin(), scene::mapping_names_table().end());
  if (budget) mappings.insert(mappings.begin(), "auto");
  pick("mapping", combo("mapping", mappings, budget && p.quality->auto_mapping ? "auto" : std::string(envmap::mapping_name(p.mapping))));

  std::vector<std::string> sizes;
  if (budget) sizes.push_back("auto");
  for (int s = 16; s <= 2048; s *= 2) sizes.push_back(std::to_string(s));
  pick("size", combo("size", sizes, budget && p.quality->auto_size ? "auto" : std::to_string(p.size)));

  const std::string update(scene::name_of(scene::kProbeUpdateNames, p.update.kind));
  pick("update", combo("update", strings(scene::kProbeUpdateNames), update));
  if (p.update.kind == scene::ProbeUpdate::TimeSliced) {
    int faces = p.update.faces_per_frame;
    if (ImGui::SliderInt("faces a frame", &faces, 1, 6) && faces != p.update.faces_per_frame)
      set = ProbeSetting{"update", fmt::format("time_sliced:{}", faces)};
  }

  std::vector<std::string> renders = strings(scene::kProbeRenderNames);
  if (p.mapping != envmap::Mapping::DualParaboloid && !budget) std::erase(renders, "direct");
  pick("render", combo("render", renders, std::string(scene::name_of(scene::kProbeRenderNames, p.render))));

  // The mirrors' box parallax as this frame draws them (the budget chooses it under a budget).
  bool parallax = false;
  for (const frame::DrawItem& d : frame.draws)
    if (d.reflective && d.probe == index && d.reflective->box_parallax) parallax = true;
  ImGui::BeginDisabled(!shown.probe.parallax_box || budget);
  if (ImGui::Checkbox(shown.probe.parallax_box ? "box parallax" : "box parallax (no box)", &parallax))
    set = ProbeSetting{"parallax", parallax ? "on" : "off"};
  ImGui::EndDisabled();

  bool has_budget = budget;
  if (ImGui::Checkbox("quality budget", &has_budget)) set = ProbeSetting{"psnr_db", has_budget ? "35" : "none"};
  if (budget) {
    ImGui::SameLine();
    double db = p.quality->psnr_db;
    if (ImGui::InputDouble("dB", &db, 0.0, 0.0, "%.1f", ImGuiInputTextFlags_EnterReturnsTrue) && db != p.quality->psnr_db)
      set = ProbeSetting{"psnr_db", fmt::format("{}", db)};
    if (!methods.budget_note().empty()) ImGui::TextWrapped("%s", methods.budget_note().c_str());
    if (const profile::ProbeChoice* c = methods.choice(shown.name))
      ImGui::TextWrapped("%s: %s", std::string(profile::to_string(c->source)).c_str(), c->reason.c_str());
  }
  ImGui::PopItemWidth();
  return set;
}

}  // namespace specula::viewer
