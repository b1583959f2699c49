// specula bench-probes SCENE.json: one probe's full update measured three ways in one run on the
// same scene: per-face passes with per-face culling, per-face passes without it (every item in
// range to every face), and one multiview pass; with --lod, culled passes at full detail against
// levels of detail, each map against the bake (docs/commands/bench-probes.md).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <vector>

#include "command_registry.h"
#include "core/error.h"
#include "core/measurement.h"
#include "frame/frustum.h"
#include "frame/probe_schedule.h"
#include "frame/probe_views.h"
#include "gpu/instance.h"
#include "profile/map_error.h"
#include "raytrace/bake_probe.h"
#include "raytrace/frame_tracer.h"
#include "render/mesh_lods.h"
#include "render/meshlet_clusters.h"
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
  bool lod = false;  // compare levels of detail with full detail instead of the culling modes
  bool clusters = false;  // count what our clusters and meshoptimizer's meshlets cull, on the CPU
  uint32_t bake_spp = 4;  // --lod: S x S rays per bake texel
  std::string shader_variants = "on";
};

struct Mode {
  const char* name;
  RenderOptions options;
  std::vector<double> gpu_ms, wall_ms;
  uint64_t submitted = 0, in_range = 0;
  double map_psnr_db = 0.0;  // --lod: the map against the bake
};

// --lod: each mode's map read back after one more update and compared with one bake of the same
// frame (the probe's mapping and size), then the ratios of the two modes.
int report_lod(const BenchProbesArgs& args, const std::string& adapter, specula::render::SceneSession& session,
               const std::string& probe, std::vector<Mode>& modes) {
  const specula::frame::FrameData frame = session.extract(0);
  const size_t index = size_t(std::find_if(frame.probes.begin(), frame.probes.end(), [&](const auto& p) { return p.name == probe; }) -
                              frame.probes.begin());
  std::fprintf(stderr, "bench-probes: baking %s\n", probe.c_str());
  const specula::raytrace::FrameTracer tracer(frame);
  std::optional<specula::envmap::EnvMap> bake;
  for (Mode& m : modes) {
    session.render(0, m.options);
    const std::optional<specula::envmap::EnvMap> map = session.renderer().read_probe(probe);
    if (!map) throw std::runtime_error(fmt::format("{}: probe \"{}\" was never updated", args.scene, probe));
    if (!bake) {
      specula::raytrace::BakeOptions options{.mapping = map->mapping, .size = frame.probes[index].probe.size,
                                             .spp = args.bake_spp, .label = args.scene};
      options.world_from_map = glm::transpose(map->world_to_map);
      bake = specula::raytrace::bake_probe(tracer.tracer(), specula::raytrace::placement_of(frame, index), options);
    }
    m.map_psnr_db = specula::profile::psnr_db(specula::profile::map_mse(*map, *bake));
  }
  const Mode &full = modes[0], &lod = modes[1];
  const double triangle_ratio = lod.submitted ? double(full.submitted) / double(lod.submitted) : 0.0;
  const double speedup = median(lod.gpu_ms) > 0.0 ? median(full.gpu_ms) / median(lod.gpu_ms) : 0.0;
  const double loss = full.map_psnr_db - lod.map_psnr_db;
  const double load = specula::load_average_1min();
  if (args.json) {
    nlohmann::json detail = nlohmann::json::array();
    for (const Mode& m : modes)
      detail.push_back({{"mode", m.name}, {"update_ms", median(m.gpu_ms)}, {"frame_wall_ms", median(m.wall_ms)},
                        {"triangles_submitted", m.submitted}, {"triangles_in_range", m.in_range},
                        {"map_psnr_db", m.map_psnr_db}});
    fmt::print("{}\n", nlohmann::json{{"scene", args.scene}, {"adapter", adapter}, {"probe", probe}, {"frames", args.frames},
                                      {"size", frame.probes[index].probe.size}, {"bake_spp", args.bake_spp}, {"load_average", load},
                                      {"triangle_ratio", triangle_ratio}, {"map_psnr_loss_db", loss},
                                      {"speedup", speedup}, {"modes", detail}}.dump(2));
    return 0;
  }
  fmt::print("{} on {}, probe {} (size {}), {} frames (medians), bake {}x{} rays per texel, load average {:.2f}\n",
             args.scene, adapter, probe, frame.probes[index].probe.size, args.frames, args.bake_spp, args.bake_spp, load);
  fmt::print("{:>6} {:>10} {:>14} {:>12} {:>12} {:>14}\n", "mode", "update ms", "frame wall ms", "submitted", "in range",
             "map PSNR dB");
  for (const Mode& m : modes)
    fmt::print("{:>6} {:>10.3f} {:>14.3f} {:>12} {:>12} {:>14.2f}\n", m.name, median(m.gpu_ms), median(m.wall_ms),
               m.submitted, m.in_range, m.map_psnr_db);
  fmt::print("triangles full / lod: {:.2f}x, map PSNR loss {:.2f} dB, speedup (full / lod update): {:.2f}x\n",
             triangle_ratio, loss, speedup);
  return 0;
}

// --clusters: the six faces' culling of the probe's items in range counted on the CPU with our
// Morton-ordered clusters (boxes; boxes and normal cones) and with meshoptimizer's meshlets of the
// same size under their boxes, their spheres, and either with the normal cone (single-sided
// items); meshlets under boxes and cones are what the renderer culls at full detail.
int report_clusters(const BenchProbesArgs& args, specula::render::SceneSession& session, const std::string& probe) {
  using namespace specula;
  const frame::FrameData f = session.extract(0);
  const int p = int(std::find_if(f.probes.begin(), f.probes.end(), [&](const auto& x) { return x.name == probe; }) - f.probes.begin());
  const frame::ProbeData& pd = f.probes[size_t(p)];
  struct Built {
    std::vector<render::MeshCluster> ours;  // with meshoptimizer's cones of our clusters
    render::MeshletClusters meshlets;
  };
  std::map<const scene::Primitive*, Built> built;  // once per primitive, as at upload
  const char* names[] = {"clusters (ours: Morton order, boxes)", "meshlets, boxes", "meshlets, spheres",
                         "meshlets, spheres and cones", "clusters (ours), boxes and cones", "meshlets, boxes and cones"};
  constexpr int kVariants = 6;
  uint64_t submitted[kVariants] = {}, in_range = 0, cluster_count[2] = {};
  auto sum = [](const std::vector<render::MeshCluster>& cs, auto&& visible) {
    uint64_t n = 0;
    for (size_t k = 0; k < cs.size(); ++k)
      if (visible(k)) n += cs[k].index_count / 3;
    return n;
  };
  for (const frame::DrawItem& item : f.draws) {
    if (!frame::probe_sees(f, p, frame::kCubeProbeFaces, item)) continue;
    const scene::Primitive& prim = item.geometry();
    auto [it, fresh] = built.try_emplace(&prim);
    if (fresh) {
      const std::vector<uint32_t> ordered = render::spatially_ordered_indices(prim);
      it->second.ours = render::build_clusters(prim, ordered);
      it->second.meshlets = render::build_meshlet_clusters(prim);
      cluster_count[0] += it->second.ours.size();
      cluster_count[1] += it->second.meshlets.clusters.size();
    }
    const Built& b = it->second;
    const uint64_t triangles = prim.indices.size() / 3;
    in_range += triangles;
    const float scale = render::max_scale(item.world);
    const glm::mat4 object_from_world = glm::inverse(item.world);
    const frame::FaceCulling culling = frame::face_culling(item);
    for (uint32_t face = 0; face < frame::kCubeProbeFaces; ++face) {
      const frame::Frustum fr =
          frame::frustum_from_view_projection(frame::cube_face_view_projection(pd.position, face, pd.probe.near, pd.probe.far));
      if (!frame::intersects(fr, item.world_bounds)) continue;
      // One cluster: drawn whole, as the renderer does.
      auto box = [&](const std::vector<render::MeshCluster>& cs) {
        if (cs.size() <= 1) return triangles;
        return sum(cs, [&](size_t k) { return frame::intersects(fr, frame::transform_aabb(item.world, cs[k].bounds)); });
      };
      submitted[0] += box(b.ours);
      submitted[1] += box(b.meshlets.clusters);
      const auto& ml = b.meshlets;
      submitted[2] += sum(ml.clusters, [&](size_t k) { return render::sphere_intersects(fr, item.world, scale, ml.bounds[k]); });
      const bool cones = culling.cull_back && !culling.mirrored;
      const glm::vec3 eye = glm::vec3(object_from_world * glm::vec4(pd.position, 1.0f));
      const auto faces_probe = [&](size_t k) { return !(cones && render::cone_faces_away(b.ours[k].cone, eye)); };
      // As the renderer culls its clusters: a single cluster is drawn whole unless it faces away.
      submitted[4] += b.ours.size() <= 1 ? (b.ours.empty() || faces_probe(0) ? triangles : 0) : sum(b.ours, [&](size_t k) {
        return frame::intersects(fr, frame::transform_aabb(item.world, b.ours[k].bounds)) && faces_probe(k);
      });
      submitted[5] += sum(ml.clusters, [&](size_t k) {
        return frame::intersects(fr, frame::transform_aabb(item.world, ml.clusters[k].bounds)) &&
               !(cones && render::cone_faces_away(ml.bounds[k], object_from_world, pd.position));
      });
      submitted[3] += sum(ml.clusters, [&](size_t k) {
        return render::sphere_intersects(fr, item.world, scale, ml.bounds[k]) &&
               !(cones && render::cone_faces_away(ml.bounds[k], object_from_world, pd.position));
      });
    }
  }
  // The renderer's own count for the same frame (meshlets culled by boxes and cones, full detail):
  // what the last row must equal.
  const render::RenderedFrame rendered = session.render(0, {.probe_lod = false, .paraboloid = render::ParaboloidMethod::FromCube,
                                                            .read_back = false});
  const auto report = std::find_if(rendered.probes.begin(), rendered.probes.end(), [&](const auto& r) { return r.name == probe; });
  const uint64_t renderer_submitted = report == rendered.probes.end() ? 0 : report->triangles_submitted;
  const double load = load_average_1min();
  if (args.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (int v = 0; v < kVariants; ++v)
      rows.push_back({{"clusters", names[v]}, {"triangles_submitted", submitted[v]},
                      {"ratio", in_range ? double(submitted[v]) / double(in_range) : 0.0}});
    fmt::print("{}\n", nlohmann::json{{"scene", args.scene}, {"probe", probe}, {"triangles_in_range", in_range},
                                      {"renderer_triangles_submitted", renderer_submitted},
                                      {"our_clusters", cluster_count[0]}, {"meshlets", cluster_count[1]},
                                      {"load_average", load}, {"variants", rows}}.dump(2));
    return 0;
  }
  fmt::print("{}, probe {}: {} triangles in range; {} clusters of ours, {} meshlets (per distinct primitive)\n", args.scene,
             probe, in_range, cluster_count[0], cluster_count[1]);
  for (int v = 0; v < kVariants; ++v)
    fmt::print("{:>40} {:>10} submitted, ratio {:.3f}\n", names[v], submitted[v],
               in_range ? double(submitted[v]) / double(in_range) : 0.0);
  fmt::print("the renderer submitted {} (culled, full detail)\n", renderer_submitted);
  return 0;
}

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

  if (args.clusters) return report_clusters(args, session, probe);

  // Non-cube mappings are measured through their cube (a direct dual paraboloid has no faces).
  // The culling modes draw full detail, so that they measure culling alone.
  std::vector<Mode> modes;
  if (args.lod)
    modes = {{"full", {.probe_faces = ProbeFaces::PerFace, .probe_culling = true, .probe_lod = false}},
             {"lod", {.probe_faces = ProbeFaces::PerFace, .probe_culling = true, .probe_lod = true}}};
  else
    modes = {{"culled", {.probe_faces = ProbeFaces::PerFace, .probe_culling = true, .probe_lod = false}},
             {"unculled", {.probe_faces = ProbeFaces::PerFace, .probe_culling = false, .probe_lod = false}},
             {"multiview", {.probe_faces = ProbeFaces::Multiview, .probe_lod = false}}};
  for (Mode& m : modes) {
    m.options.paraboloid = specula::render::ParaboloidMethod::FromCube;
    m.options.read_back = false;
    m.options.shader_variants = args.shader_variants == "on";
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
  if (args.lod) return report_lod(args, adapter.info().name, session, probe, modes);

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
  cmd->add_option("--shader-variants", args->shader_variants,
                  "Surface pipelines specialized per material features and light count (off: one uber-shader; same images)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (docs/commands/bench-probes.md)");
  cmd->add_option("--bake-spp", args->bake_spp, "--lod: S x S rays per texel of the bake the maps are measured against")
      ->check(CLI::Range(1u, 16u))->capture_default_str();
  auto* clusters = cmd->add_flag("--clusters", args->clusters, "Count what our clusters and meshoptimizer's meshlets cull (CPU only)");
  cmd->add_flag("--lod", args->lod, "Compare levels of detail with full detail, each map against the bake")->excludes(clusters);
  cmd->callback([args, &exit_code] { exit_code = run_bench_probes(*args); });
});

}  // namespace
