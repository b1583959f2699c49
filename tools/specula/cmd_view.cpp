// specula view SCENE.json | MODEL.gltf | MODEL.glb: the interactive viewer (docs/commands/view.md).
// --frames N --screenshot OUT.png renders N frames through the window's swapchain and saves the
// last one, the panel hidden: what tests compare with `specula render`.
#include "command_registry.h"
#include "probe_budget_options.h"
#include "viewer/viewer_app.h"

namespace {

const specula::cli::SpeculaCommand kView([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("view", "Open a scene file or glTF model in a window (orbit, fly, panel, hot reload)");
  auto opts = std::make_shared<specula::viewer::ViewerOptions>();
  auto scene = std::make_shared<std::string>(), screenshot = std::make_shared<std::string>(),
       input = std::make_shared<std::string>(), present = std::make_shared<std::string>("fifo");
  auto frames = std::make_shared<uint64_t>(0);
  auto no_panel = std::make_shared<bool>(false);
  cmd->add_option("scene", *scene, "Scene file (docs/scene-format.md) or a .gltf/.glb model")->required()->check(CLI::ExistingFile);
  cmd->add_option("--width", opts->width, "Window width")->check(CLI::Range(16u, 8192u))->capture_default_str();
  cmd->add_option("--height", opts->height, "Window height")->check(CLI::Range(16u, 8192u))->capture_default_str();
  cmd->add_option("--frame", opts->first_frame, "Animation frame shown first (time = frame / 30 s)")->capture_default_str();
  cmd->add_option("--frames", *frames, "Quit after this many frames (0: run until closed)")->capture_default_str();
  cmd->add_option("--screenshot", *screenshot, "PNG of the last frame (needs --frames), panel hidden");
  cmd->add_option("--input", *input, "Scripted input events (docs/commands/view.md)")->check(CLI::ExistingFile);
  cmd->add_option("--present-mode", *present, "fifo, fifo-relaxed, mailbox or immediate (fifo when unsupported)")
      ->check(CLI::IsMember({"fifo", "fifo-relaxed", "mailbox", "immediate"}))->capture_default_str();
  cmd->add_option("--msaa", opts->msaa, "Samples per pixel of the camera pass (4: multisampled, resolved; probe passes take 1)")
      ->check(CLI::IsMember({1u, 4u}))->capture_default_str();
  cmd->add_flag("--no-panel", *no_panel, "Start with the panel hidden (Tab shows it)");
  auto budget = std::make_shared<specula::cli::BudgetArgs>();
  specula::cli::add_budget_options(cmd, *budget);
  cmd->callback([=, &exit_code] {
    opts->scene = *scene;
    opts->screenshot = *screenshot;
    opts->input = *input;
    opts->panel = !*no_panel;
    if (*frames) opts->frames = *frames;
    // The viewer sets the frame and adapter; its panel's batching is not known yet, so the
    // calibration renders sorted, as the panel starts.
    opts->calibration = specula::cli::calibration_options({}, *budget, {.msaa = opts->msaa});
    if (!opts->screenshot.empty() && !opts->frames) throw CLI::ValidationError("--screenshot", "needs --frames N");
    for (auto m : {specula::gpu::PresentMode::Fifo, specula::gpu::PresentMode::FifoRelaxed,
                   specula::gpu::PresentMode::Mailbox, specula::gpu::PresentMode::Immediate})
      if (*present == specula::gpu::present_mode_name(m)) opts->present_mode = m;
    exit_code = specula::viewer::run_viewer(*opts);
  });
});

}  // namespace
