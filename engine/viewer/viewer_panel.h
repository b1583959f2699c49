#pragma once
// The viewer's Dear ImGui windows: the panel (scene, camera, probes and their controls, live
// counters with a short history graph), the help overlay listing the keys, and the last reload error.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "frame/frame_data.h"
#include "render/forward_renderer.h"
#include "scene/texture_settings.h"
#include "viewer/camera_controller.h"
#include "viewer/probe_methods.h"
#include "viewer/probe_panel.h"

namespace specula::viewer {

// One frame's live counters (summed over its passes).
struct FrameCounters {
  uint32_t draws = 0, pipelines = 0, bind_groups = 0, probe_faces = 0;
  uint64_t triangles = 0;
  double cpu_ms = 0, gpu_ms = 0;  // gpu_ms: 0 when the device has no timestamps
};
FrameCounters count_frame(const render::RenderedFrame& frame, double cpu_ms);

// The last kHistory frames' CPU and GPU milliseconds, oldest first.
class CounterHistory {
 public:
  static constexpr size_t kHistory = 120;
  void push(const FrameCounters& c);
  const std::vector<float>& cpu_ms() const { return cpu_; }
  const std::vector<float>& gpu_ms() const { return gpu_; }

 private:
  std::vector<float> cpu_, gpu_;
};

struct PanelState {
  std::string scene;              // the file shown
  uint64_t scene_frame = 0;       // animation frame
  bool playing = true;
  CameraMode camera = CameraMode::Scene;
  int probe = 0;                  // the probe selected: its controls, map, faces and boxes
  bool show_map = false;          // a view of that probe's map (read back when asked)
  bool show_faces = false;        // a view of its six cube faces (read back with the map)
  bool show_boxes = false;        // its parallax and influence boxes as lines over the 3D view
  std::string probe_error;        // why the last edit was refused
  std::string error;              // the last failed reload, file:line:column first
  std::string present_mode;
  render::Batching batching = render::Batching::Sorted;  // how the renderer batches (docs/atlases.md)
  scene::TextureSettings textures;  // the texture compression in effect (docs/compression.md)
};

struct PanelActions {
  bool refresh_views = false;        // read the selected probe back again (map and faces)
  std::optional<ProbeSetting> edit;  // a control of the selected probe changed
  std::optional<scene::TextureCompression> compression;  // another texture compression was picked
};
struct PanelTextures {
  void* map = nullptr;    // the selected probe's map, and its cube faces (ImGui texture ids)
  void* faces = nullptr;
};
PanelActions draw_panel(PanelState& state, const frame::FrameData& frame, const render::RenderedFrame& rendered,
                        const FrameCounters& counters, const CounterHistory& history, const ProbeMethods& methods,
                        const PanelTextures& textures);
void draw_help();
void draw_error(const std::string& error);

// The keys and what they do, as the help overlay lists them.
struct KeyHelp {
  const char* key;
  const char* action;
};
const std::vector<KeyHelp>& key_help();

}  // namespace specula::viewer
