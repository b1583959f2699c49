// specula demo -o out/demo.png: renders the bundled scenes/demo.json (a spinning textured cube and
// a mirror sphere with a cube-map probe on a checker floor, under an HDR sky) through the forward
// renderer, its probe's six faces in one multiview pass (docs/commands/demo.md).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "bundled_scenes.h"
#include "command_registry.h"
#include "core/image.h"
#include "gpu/instance.h"
#include "render/scene_session.h"
#include "scene/probe.h"

namespace {

struct DemoArgs {
  std::string scene = (bundled_scenes() / "demo.json").string();
  std::string output = "out/demo.png";
  uint32_t width = 960, height = 540;
  uint64_t frame = 18;  // 0.6 s: the cube turned a little, so the mirror shows two of its faces
  int probe_size = 0;   // 0: as the scene file says
};

int run_demo(const DemoArgs& args) {
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "demo"});
  specula::render::SceneSession session(device, queue, args.scene, {.width = args.width, .height = args.height});
  if (args.probe_size > 0)
    session.scene().world.each<specula::scene::EnvironmentProbe>(
        [&](specula::ecs::Entity, specula::scene::EnvironmentProbe& probe) { probe.size = args.probe_size; });
  const specula::render::RenderedFrame frame =
      session.render(args.frame, {.probe_faces = specula::render::ProbeFaces::Multiview});
  // The bytes are already sRGB-encoded by the sRGB render target: store them as they are.
  specula::save_image(args.output, specula::image_from_rgba8(frame.rgba.data(), int(frame.width), int(frame.height)),
                      specula::Encoding::Linear);
  nlohmann::json passes = nlohmann::json::array();
  for (const auto& p : frame.passes)
    passes.push_back({{"label", p.label}, {"gpu_time_ms", p.gpu_time_ms}, {"draw_calls", p.counters.draw_calls},
                      {"triangles", p.counters.triangles}, {"pipeline_binds", p.counters.pipeline_binds},
                      {"bind_group_binds", p.counters.bind_group_binds}});
  fmt::print("{}\n", nlohmann::json{{"output", args.output}, {"scene", args.scene}, {"frame", args.frame},
                                    {"adapter", adapter.info().name}, {"width", frame.width},
                                    {"height", frame.height}, {"passes", passes}}.dump(2));
  return 0;
}

const specula::cli::SpeculaCommand kDemo([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("demo", "Render the bundled demo scene (scenes/demo.json): a mirror sphere's probe, "
                                         "six faces in one multiview pass");
  auto args = std::make_shared<DemoArgs>();
  cmd->add_option("-o,--output", args->output, "Output image (PNG, or EXR)")->capture_default_str();
  cmd->add_option("--scene", args->scene, "Scene file to render instead")->capture_default_str();
  cmd->add_option("--width", args->width, "Image width")->check(CLI::Range(16u, 8192u))->capture_default_str();
  cmd->add_option("--height", args->height, "Image height")->check(CLI::Range(16u, 8192u))->capture_default_str();
  cmd->add_option("--frame", args->frame, "Frame to render (time = frame / 30 s)")->capture_default_str();
  cmd->add_option("--env-size", args->probe_size, "Cube face size of every probe (default: the scene's)")
      ->check(CLI::Range(8, 4096));
  cmd->callback([args, &exit_code] { exit_code = run_demo(*args); });
});

}  // namespace
