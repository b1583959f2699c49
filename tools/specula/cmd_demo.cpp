// specula demo -o out/demo.png: renders the built-in procedural scene (render/procedural_demo.h).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "command_registry.h"
#include "core/image.h"
#include "gpu/instance.h"
#include "render/procedural_demo.h"

namespace {

struct DemoArgs {
  std::string output = "out/demo.png";
  specula::render::DemoOptions options;
};

int run_demo(const DemoArgs& args) {
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "demo"});
  const specula::render::DemoFrame frame = specula::render::render_procedural_demo(device, queue, args.options);
  // The bytes are already sRGB-encoded by the sRGB render target: store them as they are.
  specula::save_image(args.output, specula::image_from_rgba8(frame.rgba.data(), int(frame.width), int(frame.height)),
                      specula::Encoding::Linear);
  nlohmann::json passes = nlohmann::json::array();
  for (const auto& p : frame.passes)
    passes.push_back({{"label", p.label}, {"gpu_time_ms", p.gpu_time_ms}, {"draw_calls", p.counters.draw_calls},
                      {"triangles", p.counters.triangles}, {"pipeline_binds", p.counters.pipeline_binds},
                      {"bind_group_binds", p.counters.bind_group_binds}});
  fmt::print("{}\n", nlohmann::json{{"output", args.output}, {"adapter", adapter.info().name},
                                    {"width", frame.width}, {"height", frame.height}, {"passes", passes}}.dump(2));
  return 0;
}

const specula::cli::SpeculaCommand kDemo([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("demo", "Render the built-in procedural scene (textured cube, mirror sphere)");
  auto args = std::make_shared<DemoArgs>();
  cmd->add_option("-o,--output", args->output, "Output image (PNG, or EXR)")->capture_default_str();
  cmd->add_option("--width", args->options.width, "Image width")->check(CLI::Range(16u, 8192u))->capture_default_str();
  cmd->add_option("--height", args->options.height, "Image height")->check(CLI::Range(16u, 8192u))->capture_default_str();
  cmd->add_option("--env-size", args->options.environment_size, "Cube map face size of the sphere's probe")
      ->check(CLI::Range(8u, 4096u))->capture_default_str();
  cmd->add_option("--time", args->options.time_seconds, "Animation time in seconds")->capture_default_str();
  cmd->callback([args, &exit_code] { exit_code = run_demo(*args); });
});

}  // namespace
