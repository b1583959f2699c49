#pragma once
// `specula view`: the window, its swapchain, the frame loop (input, hot reload, render, panel,
// present) and screenshots. docs/commands/view.md describes the keys and the --input format.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "gpu/swapchain.h"
#include "profile/probe_calibration.h"

namespace specula::viewer {

struct ViewerOptions {
  std::filesystem::path scene;            // scene file, or a .gltf / .glb model
  uint32_t width = 960, height = 540;     // the window's initial size
  std::optional<uint64_t> frames;         // stop after this many frames (tests, screenshots)
  uint64_t first_frame = 0;               // the animation frame shown first
  std::filesystem::path screenshot;       // written from the swapchain image of the last frame
  std::filesystem::path input;            // scripted events (input_script.h)
  bool panel = true;
  gpu::PresentMode present_mode = gpu::PresentMode::Fifo;
  uint32_t msaa = 1;                      // samples per pixel of the camera pass (1 or 4)
  // How probes with a quality budget are chosen for (cache, --no-calibrate, --recalibrate, sizes);
  // the viewer measures them on its first frame at the window's size, as `specula render` would
  // (frame, size and adapter are the viewer's own).
  profile::CalibrationOptions calibration;
};

// Returns the exit code. Throws InputError for a bad scene at start or a bad input script;
// later bad edits of the scene are shown in the window and the last good scene stays.
int run_viewer(const ViewerOptions& options);

}  // namespace specula::viewer
