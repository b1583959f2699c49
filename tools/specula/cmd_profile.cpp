// specula profile SCENE.json: per frame and per pass, every state-change count of the GPU layer,
// draws, triangles, CPU times and GPU time (docs/commands/profile.md).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "command_registry.h"
#include "gpu/instance.h"
#include "render/scene_session.h"

namespace {

using specula::render::SortMode;

struct ProfileArgs {
  std::string scene;
  uint64_t frames = 10;
  std::string sort = "state";
  bool json = false;
  uint32_t width = 960, height = 540;
};

nlohmann::json counters_json(const specula::gpu::PassCounters& c) {
  return {{"pipeline_binds", c.pipeline_binds},
          {"bind_group_binds", c.bind_group_binds},
          {"textures_bound", c.textures_bound},
          {"vertex_buffer_binds", c.vertex_buffer_binds},
          {"index_buffer_binds", c.index_buffer_binds},
          {"push_constant_updates", c.push_constant_updates},
          {"draw_calls", c.draw_calls},
          {"triangles", c.triangles},
          {"redundant_pipeline_binds", c.redundant_pipeline_binds},
          {"redundant_bind_group_binds", c.redundant_bind_group_binds},
          {"redundant_vertex_buffer_binds", c.redundant_vertex_buffer_binds},
          {"redundant_index_buffer_binds", c.redundant_index_buffer_binds}};
}

int run_profile(const ProfileArgs& args) {
  const SortMode sort = specula::render::parse_sort_mode(args.sort);
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "profile"});
  specula::render::SceneSession session(device, queue, args.scene, {.width = args.width, .height = args.height});

  nlohmann::json frames = nlohmann::json::array();
  for (uint64_t f = 0; f < args.frames; ++f) {
    const specula::render::RenderedFrame frame = session.render(f, {.sort = sort, .read_back = false});
    nlohmann::json passes = nlohmann::json::array();
    double gpu_ms = 0.0;
    for (const auto& p : frame.passes) {
      passes.push_back({{"label", p.label}, {"gpu_time_ms", p.gpu_time_ms}, {"counters", counters_json(p.counters)}});
      gpu_ms += std::max(0.0, p.gpu_time_ms);
    }
    const auto& s = frame.stats;
    frames.push_back({{"frame", f}, {"time_seconds", specula::render::frame_time(f)},
                      {"draw_items", s.draw_items}, {"culled", s.culled}, {"draws", s.drawn}, {"triangles", s.triangles},
                      {"materials", s.materials}, {"cpu_prepare_ms", s.cpu_prepare_ms}, {"cpu_queue_ms", s.cpu_queue_ms},
                      {"cpu_record_ms", s.cpu_record_ms}, {"gpu_time_ms", gpu_ms}, {"passes", passes}});
  }
  if (args.json) {
    fmt::print("{}\n", nlohmann::json{{"scene", args.scene}, {"adapter", adapter.info().name}, {"sort", args.sort},
                                      {"width", args.width}, {"height", args.height}, {"frames", frames}}.dump(2));
    return 0;
  }
  fmt::print("{} on {}, sort {}, {}x{}\n", args.scene, adapter.info().name, args.sort, args.width, args.height);
  fmt::print("{:>5} {:>6} {:>6} {:>9} {:>9} {:>10} {:>8} {:>8} {:>10} {:>9}\n", "frame", "draws", "culled", "triangles",
             "pipelines", "bindgroups", "textures", "vbuffers", "record ms", "gpu ms");
  for (const auto& f : frames) {
    const auto& c = f["passes"][0]["counters"];
    fmt::print("{:>5} {:>6} {:>6} {:>9} {:>9} {:>10} {:>8} {:>8} {:>10.3f} {:>9.3f}\n", f["frame"].get<uint64_t>(),
               f["draws"].get<uint32_t>(), f["culled"].get<uint32_t>(), f["triangles"].get<uint64_t>(),
               c["pipeline_binds"].get<uint32_t>(), c["bind_group_binds"].get<uint32_t>(),
               c["textures_bound"].get<uint32_t>(), c["vertex_buffer_binds"].get<uint32_t>(),
               f["cpu_record_ms"].get<double>(), f["gpu_time_ms"].get<double>());
  }
  return 0;
}

const specula::cli::SpeculaCommand kProfile([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("profile", "Render frames of a scene and report state changes, draws and times");
  auto args = std::make_shared<ProfileArgs>();
  cmd->add_option("scene", args->scene, "Scene file (docs/scene-format.md)")->required();
  cmd->add_option("--frames", args->frames, "Frames to render")->check(CLI::Range(uint64_t{1}, uint64_t{100000}))
      ->capture_default_str();
  cmd->add_option("--sort", args->sort, "Draw order: none (scene order) or state (sort keys)")
      ->check(CLI::IsMember({"none", "state"}))->capture_default_str();
  cmd->add_option("--width", args->width, "Image width")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_option("--height", args->height, "Image height")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (docs/commands/profile.md)");
  cmd->callback([args, &exit_code] { exit_code = run_profile(*args); });
});

}  // namespace
