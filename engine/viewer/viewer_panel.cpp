#include "viewer/viewer_panel.h"

#include <imgui.h>

#include <algorithm>

#include "envmap/mapping.h"
#include "scene/scene_file_names.h"

namespace specula::viewer {
namespace {

const char* update_name(scene::ProbeUpdate u) {
  switch (u) {
    case scene::ProbeUpdate::EveryFrame: return "every_frame";
    case scene::ProbeUpdate::Once: return "once";
    case scene::ProbeUpdate::TimeSliced: return "time_sliced";
    case scene::ProbeUpdate::OnChange: return "on_change";
  }
  return "once";
}

}  // namespace

FrameCounters count_frame(const render::RenderedFrame& frame, double cpu_ms) {
  FrameCounters c;
  for (const gpu::PassReport& p : frame.passes) {
    c.draws += p.counters.draw_calls;
    c.pipelines += p.counters.pipeline_binds;
    c.bind_groups += p.counters.bind_group_binds;
    c.triangles += p.counters.triangles;
    if (p.gpu_time_ms > 0) c.gpu_ms += p.gpu_time_ms;
  }
  for (const render::ProbeReport& p : frame.probes) c.probe_faces += p.faces_rendered;
  c.cpu_ms = cpu_ms;
  return c;
}

void CounterHistory::push(const FrameCounters& c) {
  if (cpu_.size() == kHistory) {
    cpu_.erase(cpu_.begin());
    gpu_.erase(gpu_.begin());
  }
  cpu_.push_back(float(c.cpu_ms));
  gpu_.push_back(float(c.gpu_ms));
}

const std::vector<KeyHelp>& key_help() {
  static const std::vector<KeyHelp> keys = {
      {"H / F1", "this help"},           {"Tab", "show or hide the panel"},
      {"F", "frame to fit"},             {"C", "camera: scene, orbit, fly"},
      {"R", "reload the scene file"},    {"P / F12", "screenshot to PNG (panel hidden)"},
      {"Space", "play or pause"},        {". (period)", "step one frame (paused)"},
      {"W A S D Q E", "fly: move"},      {"left drag", "orbit or turn"},
      {"right drag", "orbit: pan"},      {"wheel", "orbit: zoom"},
      {"Esc", "quit"},
  };
  return keys;
}

PanelActions draw_panel(PanelState& state, const frame::FrameData& frame, const render::RenderedFrame& rendered,
                        const FrameCounters& counters, const CounterHistory& history, const ProbeMethods& methods,
                        const PanelTextures& textures) {
  PanelActions actions;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  // 330 wide, as tall as its content up to the window's height (the probe controls and views
  // grow and shrink with the selection).
  ImGui::SetNextWindowSizeConstraints(ImVec2(330, 0), ImVec2(330, std::max(ImGui::GetIO().DisplaySize.y - 16.0f, 100.0f)));
  ImGui::Begin("specula view", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextUnformatted(state.scene.c_str());
  ImGui::Text("frame %llu (%.2f s)  %s", static_cast<unsigned long long>(state.scene_frame), frame.time_seconds,
              state.playing ? "playing" : "paused");
  ImGui::Text("camera: %s   present: %s", camera_mode_name(state.camera), state.present_mode.c_str());

  if (ImGui::CollapsingHeader("Counters", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Text("draws %u  pipelines %u  bind groups %u", counters.draws, counters.pipelines, counters.bind_groups);
    ImGui::Text("triangles %llu  probe faces %u", static_cast<unsigned long long>(counters.triangles), counters.probe_faces);
    ImGui::Text("CPU %.2f ms  GPU %.2f ms", counters.cpu_ms, counters.gpu_ms);
    const auto plot = [](const char* label, const std::vector<float>& v) {
      const float top = v.empty() ? 1.0f : std::max(1.0f, *std::max_element(v.begin(), v.end()));
      ImGui::PlotLines(label, v.data(), int(v.size()), 0, nullptr, 0.0f, top, ImVec2(0, 40));
    };
    plot("CPU ms", history.cpu_ms());
    plot("GPU ms", history.gpu_ms());
  }

  if (ImGui::CollapsingHeader("Probes", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (frame.probes.empty()) ImGui::TextUnformatted("(none)");
    for (size_t i = 0; i < frame.probes.size(); ++i) {
      const frame::ProbeData& p = frame.probes[i];
      const uint32_t faces = i < rendered.probes.size() ? rendered.probes[i].faces_rendered : 0;
      ImGui::PushID(int(i));
      if (ImGui::RadioButton(p.name.c_str(), state.probe == int(i)) && state.probe != int(i)) {
        state.probe = int(i);
        actions.refresh_views = true;
      }
      ImGui::Text("  %s %d, update %s, parallax %s, faces %u", std::string(envmap::mapping_name(p.probe.mapping)).c_str(),
                  p.probe.size, update_name(p.probe.update.kind), p.probe.parallax_box ? "box" : "none", faces);
      ImGui::PopID();
    }
    if (!frame.probes.empty()) {
      actions.edit = draw_probe_controls(frame, state.probe, methods);
      if (!state.probe_error.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
        ImGui::TextWrapped("%s", state.probe_error.c_str());
        ImGui::PopStyleColor();
      }
      if (ImGui::Checkbox("view map", &state.show_map) && state.show_map) actions.refresh_views = true;
      ImGui::SameLine();
      if (ImGui::Checkbox("cube faces", &state.show_faces) && state.show_faces) actions.refresh_views = true;
      ImGui::SameLine();
      ImGui::Checkbox("boxes", &state.show_boxes);
      ImGui::SameLine();
      if (ImGui::Button("refresh")) actions.refresh_views = true;
      if (state.show_map && textures.map) ImGui::Image(textures.map, ImVec2(300, 150));
      if (state.show_faces && textures.faces) ImGui::Image(textures.faces, ImVec2(300, 50));
    }
  }

  if (ImGui::CollapsingHeader("Batching", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (render::Batching b : {render::Batching::None, render::Batching::Sorted, render::Batching::Atlas}) {
      if (ImGui::RadioButton(std::string(render::to_string(b)).c_str(), state.batching == b)) state.batching = b;
      ImGui::SameLine();
    }
    ImGui::NewLine();
    if (state.batching == render::Batching::Atlas)
      ImGui::Text("atlas: %u pages, %.1f MiB", rendered.stats.atlas_pages, double(rendered.stats.atlas_bytes) / (1 << 20));
  }
  if (ImGui::CollapsingHeader("Textures", ImGuiTreeNodeFlags_DefaultOpen)) {
    // Every setting this build encodes; picking one loads the scene again (the cache keeps it cheap).
    for (size_t i = 0; i < scene::kTextureCompressionNames.size(); ++i) {
      const auto c = scene::TextureCompression(i);
      const std::string name(scene::kTextureCompressionNames[i]);
      if (ImGui::RadioButton(name.c_str(), state.textures.compression == c) && state.textures.compression != c)
        actions.compression = c;
      ImGui::SameLine();
    }
    ImGui::NewLine();
    ImGui::Text("%.2f MiB of textures on the GPU", double(rendered.stats.texture_bytes) / (1 << 20));
  }

  ImGui::End();
  return actions;
}

void draw_help() {
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f),
                          ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::Begin("keys", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
  for (const KeyHelp& k : key_help()) ImGui::Text("%-12s %s", k.key, k.action);
  ImGui::End();
}

void draw_error(const std::string& error) {
  ImGui::SetNextWindowPos(ImVec2(8, ImGui::GetIO().DisplaySize.y - 8), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::Begin("reload failed (showing the last good scene)", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
  ImGui::TextUnformatted(error.c_str());
  ImGui::PopStyleColor();
  ImGui::End();
}

}  // namespace specula::viewer
