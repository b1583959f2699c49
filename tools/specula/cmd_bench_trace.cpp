// specula bench-trace SCENE.json --json: Embree throughput raw and through the bake, on 1 and 2
// threads, BVH update costs, and a 6x128^2 cube probe traced (docs/commands/bench-trace.md).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "command_registry.h"
#include "frame/scene_frames.h"
#include "gpu/instance.h"
#include "raytrace/bake_all.h"
#include "raytrace/frame_tracer.h"
#include "raytrace/throughput.h"
#include "render/forward_renderer.h"

namespace {

namespace rt = specula::raytrace;

struct BenchTraceArgs {
  std::string scene;
  bool json = false;
  uint64_t frame = 0;
  int size = 128;
  double seconds = 0.5;
  int repeat = 3;
  std::string only;  // raw, packet, bake, bake_ray_by_ray or oneshot: that measurement alone (for a profiler)
};

// The cube the issue compares with the rasterizer: 6 faces of 128^2.
constexpr int kCubeFaceSize = 128;

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The same cube rasterized: a 6x128^2 cube probe at the same place, one pass per face with
// per-face culling, on the default Vulkan device (lavapipe: every CPU thread). The GPU time of
// its six face passes (timestamps; lavapipe's measure CPU time), best of three updates after a
// warm-up; the mip rebuild is left out, as the trace makes none.
double raster_cube_ms(specula::frame::FrameData frame, const rt::ProbePlacement& at) {
  namespace render = specula::render;
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "bench-trace raster cube"});
  frame.probes = {{.name = "bench cube", .position = at.centre}};
  specula::frame::ProbeData& probe = frame.probes.front();
  probe.probe.mapping = specula::envmap::Mapping::Cube;
  probe.probe.size = kCubeFaceSize;
  probe.probe.near = at.near;
  probe.probe.far = at.far;
  probe.probe.update = {specula::scene::ProbeUpdate::EveryFrame, 1};
  for (specula::frame::DrawItem& d : frame.draws) {  // the readers of the traced probe are left out there too
    d.probe = d.probe == at.probe ? 0 : -1;
    d.blend_probe = d.blend_probe == at.probe ? 0 : -1;
  }
  render::ForwardRenderer renderer(device, queue);
  const render::RenderOptions options{.update_unused_probes = true, .read_back = false, .label = "bench-trace"};
  double best = 1e300;
  for (int i = 0; i < 4; ++i) {
    const render::RenderedFrame f = renderer.render(frame, options);
    // Its face passes (frame 0 also clears the new textures: left out as a warm-up).
    if (i > 0) best = std::min(best, f.probes.front().render_gpu_ms);
  }
  return best;
}

int run_bench_trace(const BenchTraceArgs& a) {
  specula::frame::SceneFrames frames(a.scene);
  const specula::frame::FrameData frame = frames.frame({.frame = a.frame});
  auto start = std::chrono::steady_clock::now();
  const rt::FrameTracer tracer(frame);
  const double build_ms = ms_since(start);  // BVHs, textures and environment

  // Where the probe rays start: the first probe by name (its readers left out), else the camera.
  rt::ProbePlacement at{.centre = frame.camera.position, .near = frame.camera.lens.near, .far = frame.camera.lens.far};
  std::string origin = "camera";
  if (!frame.probes.empty()) {
    const size_t first = rt::probes_of_shard(frame.probes, {0, 1}).front();
    at = rt::placement_of(frame, first);
    origin = "probe " + frame.probes[first].name;
  }
  const auto mapping = specula::envmap::Mapping::Cube;
  const rt::BakeOptions bake_options{.mapping = mapping, .size = a.size, .spp = 1};
  start = std::chrono::steady_clock::now();
  const rt::BakeRays rays(tracer.tracer(), bake_options);
  const double rays_ms = ms_since(start);
  // Raw traces exactly the bake's primary rays: its texel-centre directions with its ray mask.
  const uint32_t mask = tracer.tracer().seen_by_probe(at.probe).ray_mask();
  nlohmann::json out;
  out["scene"] = a.scene;
  out["origin"] = origin;
  out["triangles"] = tracer.scene().triangle_count();
  out["instances"] = tracer.scene().instance_count();
  out["distinct_primitives"] = tracer.scene().distinct_primitive_count();
  out["rays_per_pass"] = rays.centres().size();
  out["repetitions"] = a.repeat;
  out["build_ms"] = build_ms;
  out["bake_rays_ms"] = rays_ms;
  // Best of a.repeat, each measurement at least a.seconds long; raw and bake interleaved so that
  // both see the same machine (other processes only ever slow a measurement down).
  rt::Throughput raw[2], packet[2], bake[2], oneshot[2], ray_by_ray[2];
  for (int r = 0; r < a.repeat; ++r)
    for (int threads : {1, 2}) {
      const auto better = [](rt::Throughput& best, const rt::Throughput& t) {
        if (t.mrays_per_second > best.mrays_per_second) best = t;
      };
      rt::BakeOptions options = bake_options;
      options.threads = threads;
      const auto wanted = [&](const char* kind) { return a.only.empty() || a.only == kind; };
      if (wanted("raw"))
        better(raw[threads - 1], rt::raw_intersect_throughput(tracer.scene(), at.centre, rays.centres(), at.near, at.far,
                                                               mask, threads, a.seconds));
      if (wanted("packet"))
        better(packet[threads - 1], rt::raw_coherent_throughput(tracer.scene(), at.centre, rays, at.near, at.far, mask, threads,
                                                                   a.seconds));
      if (wanted("bake")) better(bake[threads - 1], rt::bake_throughput(tracer.tracer(), at, options, &rays, a.seconds));
      if (wanted("oneshot")) better(oneshot[threads - 1], rt::bake_throughput(tracer.tracer(), at, options, nullptr, a.seconds));
      // The same bake shading ray by ray (the reference the packet shading equals): on one
      // thread only, where it measures what packets save without the machine's scaling in it.
      if (threads == 1 && wanted("bake_ray_by_ray")) {
        options.shade_packets = false;
        better(ray_by_ray[0], rt::bake_throughput(tracer.tracer(), at, options, &rays, a.seconds));
      }
    }
  if (!a.only.empty()) {
    for (int threads : {1, 2})
      for (const auto& [kind, t] : {std::pair{"raw", raw}, {"raw_packet", packet}, {"bake", bake}, {"bake_oneshot", oneshot},
                                    {"bake_ray_by_ray", ray_by_ray}})
        if (t[threads - 1].rays > 0) out[fmt::format("{}_mrays_{}t", kind, threads)] = t[threads - 1].mrays_per_second;
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  for (int threads : {1, 2}) {
    out[fmt::format("raw_mrays_{}t", threads)] = raw[threads - 1].mrays_per_second;
    out[fmt::format("bake_mrays_{}t", threads)] = bake[threads - 1].mrays_per_second;
    out[fmt::format("bake_oneshot_mrays_{}t", threads)] = oneshot[threads - 1].mrays_per_second;
    out[fmt::format("raw_packet_mrays_{}t", threads)] = packet[threads - 1].mrays_per_second;
    out[fmt::format("hit_fraction_{}t", threads)] = double(raw[threads - 1].hits) / double(raw[threads - 1].rays);
    out[fmt::format("raw_mrays_per_cpu_s_{}t", threads)] = raw[threads - 1].mrays_per_cpu_second;
    out[fmt::format("bake_mrays_per_cpu_s_{}t", threads)] = bake[threads - 1].mrays_per_cpu_second;
  }
  const double raw1 = out["raw_mrays_1t"], raw2 = out["raw_mrays_2t"];
  const double bake1 = out["bake_mrays_1t"], bake2 = out["bake_mrays_2t"];
  const double once1 = out["bake_oneshot_mrays_1t"], once2 = out["bake_oneshot_mrays_2t"];
  out["bake_over_raw_1t"] = bake1 / raw1;
  out["bake_over_raw_2t"] = bake2 / raw2;
  out["bake_oneshot_over_raw_1t"] = once1 / raw1;
  out["bake_oneshot_over_raw_2t"] = once2 / raw2;
  // Against the traversal the bake itself runs (packets): how much of the bake is shading.
  out["bake_over_raw_packet_1t"] = bake1 / double(out["raw_packet_mrays_1t"]);
  out["bake_over_raw_packet_2t"] = bake2 / double(out["raw_packet_mrays_2t"]);
  out["bake_ray_by_ray_mrays_1t"] = ray_by_ray[0].mrays_per_second;
  out["bake_ray_by_ray_over_raw_packet_1t"] = ray_by_ray[0].mrays_per_second / double(out["raw_packet_mrays_1t"]);
  out["packet_shading_speedup_1t"] = bake1 / ray_by_ray[0].mrays_per_second;
  // The same by CPU time, which other processes on a busy machine disturb less than the clock.
  out["bake_ray_by_ray_mrays_per_cpu_s_1t"] = ray_by_ray[0].mrays_per_cpu_second;
  out["raw_packet_mrays_per_cpu_s_1t"] = packet[0].mrays_per_cpu_second;
  out["packet_shading_speedup_cpu_1t"] = bake[0].mrays_per_cpu_second / ray_by_ray[0].mrays_per_cpu_second;
  out["bake_over_raw_packet_cpu_1t"] = bake[0].mrays_per_cpu_second / packet[0].mrays_per_cpu_second;
  out["bake_ray_by_ray_over_raw_packet_cpu_1t"] = ray_by_ray[0].mrays_per_cpu_second / packet[0].mrays_per_cpu_second;
  out["raw_scaling_1_to_2t"] = raw2 / raw1;
  out["bake_scaling_1_to_2t"] = bake2 / bake1;
  out["bake_oneshot_scaling_1_to_2t"] = once2 / once1;
  // Rays per CPU-second depend less on what else the machine runs: the bake's own cost against
  // raw. (CPU time says nothing about scaling: serial code would show the same rate per
  // CPU-second on any thread count; only the clock ratios above measure it.)
  out["bake_over_raw_cpu_1t"] = bake[0].mrays_per_cpu_second / raw[0].mrays_per_cpu_second;
  out["goal_bake_ge_80pct_raw"] = bake1 / raw1 >= 0.8 && bake2 / raw2 >= 0.8;
  out["goal_scaling_ge_1_7"] = bake2 / bake1 >= 1.7;
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) out["load_average_1min"] = load[0];  // a shared machine: read scaling with it

  // One 6x128^2 cube probe, shaded, on every hardware thread: best of three.
  double trace_cube_ms = 1e300;
  for (int i = 0; i < 3; ++i) {
    start = std::chrono::steady_clock::now();
    const auto cube = rt::bake_probe(tracer.tracer(), at, {.mapping = mapping, .size = kCubeFaceSize});  // one-off
    trace_cube_ms = std::min(trace_cube_ms, ms_since(start));
  }
  out["trace_cube_ms"] = trace_cube_ms;
  out["raster_cube_ms"] = raster_cube_ms(frame, at);

  // BVH costs when objects move: the next frame's transforms written in place (top level
  // recommitted), against a rebuild from scratch.
  rt::TraceScene moving(frame);
  const specula::frame::FrameData next = frames.frame({.frame = a.frame + 1});
  const rt::UpdateCost update = moving.update(next);
  out["update_ms"] = update.milliseconds;
  out["update_rebuilt"] = update.rebuilt;
  out["update_moved_instances"] = update.moved_instances;
  out["rebuild_ms"] = moving.rebuild(next).milliseconds;
  rt::TraceScene dynamic(frame, {.dynamic = true});
  out["update_dynamic_ms"] = dynamic.update(next).milliseconds;

  if (a.json) {
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    for (const auto& [key, value] : out.items()) std::printf("%-26s %s\n", key.c_str(), value.dump().c_str());
  }
  return 0;
}

const specula::cli::SpeculaCommand kBenchTrace([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bench-trace", "Measure Embree throughput raw and through the bake (1 and 2 threads)");
  auto a = std::make_shared<BenchTraceArgs>();
  cmd->add_option("SCENE", a->scene, "Scene file (scenes/*.json)")->required();
  cmd->add_flag("--json", a->json, "Print one JSON object");
  cmd->add_option("--frame", a->frame, "Frame index")->capture_default_str();
  cmd->add_option("--size", a->size, "Cube face size of the measured rays")->check(CLI::Range(4, 4096))->capture_default_str();
  cmd->add_option("--seconds", a->seconds, "Minimum time per measurement")->check(CLI::Range(0.01, 60.0))->capture_default_str();
  cmd->add_option("--only", a->only, "Run one measurement alone, for a profiler: raw, packet, bake, bake_ray_by_ray or oneshot")
      ->check(CLI::IsMember({"raw", "packet", "bake", "bake_ray_by_ray", "oneshot"}));
  cmd->add_option("--repeat", a->repeat, "Measurements of each kind; the best counts")->check(CLI::Range(1, 100))->capture_default_str();
  cmd->callback([a, &exit_code] { exit_code = run_bench_trace(*a); });
});

}  // namespace
