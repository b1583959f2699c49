// specula bench-probes SCENE.json: one probe's full update measured three ways in one run on the
// same scene: per-face passes with per-face culling, per-face passes without it (every item in
// range to every face), and one multiview pass (docs/commands/bench-probes.md).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "command_registry.h"
#include "core/error.h"
#include "core/measurement.h"
#include "frame/probe_schedule.h"
#include "gpu/instance.h"
#include "render/scene_session.h"
#include "scene/probe.h"
#include "scene/scene_file.h"

namespace {

using specula::render::ProbeFaces;
using specula::render::RenderOptions;
using specula::median;

struct BenchProbesArgs {
  std::string scene;
  uint64_t frames = 10;
  int size = 0;  // 0: the scene's
  std::string probe;  // empty: the first probe a visible mirror reads
  uint32_t width = 64, height = 36;
  bool json = false;
};

struct Mode {
  const char* name;
  RenderOptions options;
  std::vector<double> gpu_ms, wall_ms;
  uint64_t submitted = 0, in_range = 0;
};

int run_bench_probes(const BenchProbesArgs& args) {
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "bench-probes"});
  specula::render::SceneSession session(device, queue, args.scene, {.width = args.width, .height = args.height});

  // Every probe updates fully each frame (the policy under test is the update itself), at --size.
  specula::ecs::World& world = session.scene().world;
  bool any = false;
  world.each<specula::scene::EnvironmentProbe>([&](specula::ecs::Entity, specula::scene::EnvironmentProbe& p) {
    p.update = {.kind = specula::scene::ProbeUpdate::EveryFrame};
    if (args.size > 0) p.size = args.size;
    any = true;
  });
  if (!any) throw specula::InputError(args.scene, "the scene has no probe to benchmark");

  // The probe: named, or the first one a visible mirror reads (the renderer updates no other).
  std::string probe = args.probe;
  {
    const specula::frame::FrameData frame = session.extract(0);
    const auto used = specula::frame::probes_in_use(frame);
    bool found = false;
    for (size_t i = 0; i < frame.probes.size() && !found; ++i)
      if (probe.empty() ? bool(used[i]) : frame.probes[i].name == probe) {
        found = true;
        probe = frame.probes[i].name;
        if (!used[i]) throw specula::InputError(args.scene, fmt::format("probe \"{}\": no visible mirror reads it, so it is never updated", probe));
      }
    if (!found)
      throw specula::InputError(args.scene, args.probe.empty() ? "no visible mirror reads any probe: nothing would be updated"
                                                               : fmt::format("no probe is named \"{}\"", args.probe));
  }

  // Non-cube mappings are measured through their cube (a direct dual paraboloid has no faces).
  std::vector<Mode> modes = {
      {"culled", {.probe_faces = ProbeFaces::PerFace, .probe_culling = true}},
      {"unculled", {.probe_faces = ProbeFaces::PerFace, .probe_culling = false}},
      {"multiview", {.probe_faces = ProbeFaces::Multiview}},
  };
  for (Mode& m : modes) {
    m.options.paraboloid = specula::render::ParaboloidMethod::FromCube;
    m.options.read_back = false;
  }

  // Rounds alternate the modes on the same renderer and the same (static) frame, so that load on a
  // shared machine falls on all three alike. Round 0 is a warm-up: pipelines, uploads, textures.
  using Clock = std::chrono::steady_clock;
  for (uint64_t round = 0; round <= args.frames; ++round) {
    std::fprintf(stderr, "\rbench-probes: round %llu/%llu", (unsigned long long)round, (unsigned long long)args.frames);
    for (Mode& m : modes) {
      const auto start = Clock::now();
      const specula::render::RenderedFrame frame = session.render(0, m.options);
      const double wall = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      const auto it = std::find_if(frame.probes.begin(), frame.probes.end(), [&](const auto& r) { return r.name == probe; });
      if (it == frame.probes.end() || it->faces_rendered != 6)
        throw std::runtime_error(fmt::format("{}: probe \"{}\" was not fully updated in mode {}", args.scene, probe, m.name));
      m.submitted = it->triangles_submitted;
      m.in_range = it->triangles_in_range;
      if (round == 0) continue;
      // The faces themselves: the mip and conversion passes that follow are the same work in every
      // mode, so they are left out.
      m.gpu_ms.push_back(it->render_gpu_ms);
      m.wall_ms.push_back(wall);
    }
  }
  std::fprintf(stderr, "\n");

  auto ratio = [](const Mode& m) { return m.in_range ? double(m.submitted) / double(m.in_range) : 0.0; };
  const double culled = median(modes[0].gpu_ms), unculled = median(modes[1].gpu_ms);
  if (args.json) {
    nlohmann::json detail = nlohmann::json::array();
    for (const Mode& m : modes)
      detail.push_back({{"mode", m.name}, {"update_ms", median(m.gpu_ms)}, {"frame_wall_ms", median(m.wall_ms)},
                        {"triangles_submitted", m.submitted}, {"triangles_in_range", m.in_range}, {"ratio", ratio(m)}});
    fmt::print("{}\n", nlohmann::json{{"scene", args.scene}, {"adapter", adapter.info().name}, {"probe", probe},
                                      {"frames", args.frames}, {"width", args.width}, {"height", args.height},
                                      {"culled_update_ms", culled}, {"unculled_update_ms", unculled},
                                      {"multiview_update_ms", median(modes[2].gpu_ms)},
                                      {"culled_ratio", ratio(modes[0])}, {"unculled_ratio", ratio(modes[1])},
                                      {"multiview_ratio", ratio(modes[2])},
                                      {"speedup", culled > 0.0 ? unculled / culled : 0.0}, {"modes", detail}}.dump(2));
    return 0;
  }
  fmt::print("{} on {}, probe {}, {} frames (medians), camera {}x{}\n", args.scene, adapter.info().name, probe,
             args.frames, args.width, args.height);
  fmt::print("{:>10} {:>10} {:>14} {:>12} {:>12} {:>7}\n", "mode", "update ms", "frame wall ms", "submitted", "in range",
             "ratio");
  for (const Mode& m : modes)
    fmt::print("{:>10} {:>10.3f} {:>14.3f} {:>12} {:>12} {:>7.3f}\n", m.name, median(m.gpu_ms), median(m.wall_ms),
               m.submitted, m.in_range, ratio(m));
  fmt::print("speedup (unculled / culled update): {:.2f}x\n", culled > 0.0 ? unculled / culled : 0.0);
  return 0;
}

const specula::cli::SpeculaCommand kBenchProbes([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bench-probes", "Time a probe's full update with per-face culling, without, and multiview");
  auto args = std::make_shared<BenchProbesArgs>();
  cmd->add_option("scene", args->scene, "Scene file (docs/scene-format.md)")->required();
  cmd->add_option("--frames", args->frames, "Measured frames per mode (after one warm-up)")
      ->check(CLI::Range(uint64_t{1}, uint64_t{10000}))->capture_default_str();
  cmd->add_option("--size", args->size, "Probe size in texels (default: the scene's)")->check(CLI::Range(1, 4096));
  cmd->add_option("--probe", args->probe, "Probe entity (default: the first a visible mirror reads)");
  cmd->add_option("--width", args->width, "Camera image width")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_option("--height", args->height, "Camera image height")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (docs/commands/bench-probes.md)");
  cmd->callback([args, &exit_code] { exit_code = run_bench_probes(*args); });
});

}  // namespace
