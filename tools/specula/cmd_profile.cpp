// specula profile SCENE.json: per frame and per pass, every state-change count of the GPU layer,
// draws, triangles, CPU times and GPU time, and what each probe's update did (docs/commands/profile.md).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "command_registry.h"
#include "envmap/mapping.h"
#include "gpu/instance.h"
#include "render/scene_session.h"

namespace {

using specula::render::SortMode;

struct ProfileArgs {
  std::string scene;
  uint64_t frames = 10;
  std::string sort = "state";
  std::string probe_faces = "per-face";
  std::string probe_culling = "on";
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

nlohmann::json probe_json(const specula::render::ProbeReport& p) {
  return {{"name", p.name},
          {"mapping", std::string(specula::envmap::mapping_name(p.mapping))},
          {"size", p.size},
          {"faces_rendered", p.faces_rendered},
          {"passes", p.passes},
          {"converted", p.converted},
          {"triangles_submitted", p.triangles_submitted},
          {"triangles_in_range", p.triangles_in_range},
          {"gpu_ms", p.gpu_ms},
          {"memory_bytes", p.memory_bytes}};
}

int run_profile(const ProfileArgs& args) {
  const SortMode sort = specula::render::parse_sort_mode(args.sort);
  const specula::render::RenderOptions options{
      .sort = sort,
      .probe_faces = args.probe_faces == "multiview" ? specula::render::ProbeFaces::Multiview
                                                     : specula::render::ProbeFaces::PerFace,
      .probe_culling = args.probe_culling == "on",
      .read_back = false};
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "profile"});
  specula::render::SceneSession session(device, queue, args.scene, {.width = args.width, .height = args.height});

  nlohmann::json frames = nlohmann::json::array();
  for (uint64_t f = 0; f < args.frames; ++f) {
    const specula::render::RenderedFrame frame = session.render(f, options);
    nlohmann::json passes = nlohmann::json::array();
    double gpu_ms = 0.0;
    for (const auto& p : frame.passes) {
      passes.push_back({{"label", p.label}, {"gpu_time_ms", p.gpu_time_ms}, {"counters", counters_json(p.counters)}});
      gpu_ms += std::max(0.0, p.gpu_time_ms);
    }
    nlohmann::json probes = nlohmann::json::array();
    for (const auto& p : frame.probes) probes.push_back(probe_json(p));
    const auto& s = frame.stats;
    frames.push_back({{"frame", f}, {"time_seconds", specula::frame::frame_time(f)},
                      {"draw_items", s.draw_items}, {"culled", s.culled}, {"draws", s.drawn}, {"triangles", s.triangles},
                      {"materials", s.materials}, {"prepare_ms", s.cpu_prepare_ms}, {"queue_ms", s.cpu_queue_ms},
                      {"probes_ms", s.cpu_probes_ms}, {"record_ms", s.cpu_record_ms}, {"gpu_time_ms", gpu_ms},
                      {"passes", passes},
                      {"probes", probes}});
  }
  if (args.json) {
    fmt::print("{}\n", nlohmann::json{{"scene", args.scene}, {"adapter", adapter.info().name}, {"sort", args.sort},
                                      {"probe_faces", args.probe_faces}, {"probe_culling", args.probe_culling},
                                      {"width", args.width}, {"height", args.height}, {"frames", frames}}.dump(2));
    return 0;
  }
  fmt::print("{} on {}, sort {}, probes {} (culling {}), {}x{}\n", args.scene, adapter.info().name, args.sort,
             args.probe_faces, args.probe_culling, args.width, args.height);
  fmt::print("{:>5} {:>6} {:>6} {:>9} {:>9} {:>10} {:>8} {:>8} {:>10} {:>9} {:>11} {:>9}\n", "frame", "draws", "culled",
             "triangles", "pipelines", "bindgroups", "textures", "vbuffers", "record ms", "gpu ms", "probe faces",
             "probe ms");
  for (const auto& f : frames) {
    // The camera's pass: probe passes come before it, so it is the last one, not the first.
    const auto& c = f["passes"].back()["counters"];
    uint32_t probe_faces = 0;
    double probe_ms = 0.0;
    for (const auto& p : f["probes"]) probe_faces += p["faces_rendered"].get<uint32_t>(), probe_ms += p["gpu_ms"].get<double>();
    fmt::print("{:>5} {:>6} {:>6} {:>9} {:>9} {:>10} {:>8} {:>8} {:>10.3f} {:>9.3f} {:>11} {:>9.3f}\n", f["frame"].get<uint64_t>(),
               f["draws"].get<uint32_t>(), f["culled"].get<uint32_t>(), f["triangles"].get<uint64_t>(),
               c["pipeline_binds"].get<uint32_t>(), c["bind_group_binds"].get<uint32_t>(),
               c["textures_bound"].get<uint32_t>(), c["vertex_buffer_binds"].get<uint32_t>(),
               f["record_ms"].get<double>(), f["gpu_time_ms"].get<double>(), probe_faces, probe_ms);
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
  cmd->add_option("--probe-faces", args->probe_faces, "Cube probe faces: per-face (one pass each) or multiview (one pass)")
      ->check(CLI::IsMember({"per-face", "multiview"}))->capture_default_str();
  cmd->add_option("--probe-culling", args->probe_culling, "Per-face frustum and cluster culling of probe passes")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd->add_option("--width", args->width, "Image width")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_option("--height", args->height, "Image height")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (docs/commands/profile.md)");
  cmd->callback([args, &exit_code] { exit_code = run_profile(*args); });
});

}  // namespace
