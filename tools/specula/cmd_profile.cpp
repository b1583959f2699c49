// specula profile SCENE.json: per frame and per pass, every state-change count of the GPU layer,
// draws, triangles, CPU times and GPU time, and what each probe's update did (docs/commands/profile.md).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "command_registry.h"
#include "probe_budget_options.h"
#include "core/measurement.h"
#include "envmap/mapping.h"
#include "frame/paraboloid_warp.h"
#include "gpu/instance.h"
#include "profile/batching_comparison.h"
#include "profile/json_number.h"
#include "profile/texture_comparison.h"
#include "profile/traced_probes.h"
#include "render/scene_session.h"
#include "scene/scene_file_names.h"

namespace {

using specula::render::SortMode;

struct ProfileArgs {
  std::string scene;
  uint64_t frames = 10;
  std::string sort = "state";
  std::string batching;  // none | sorted | atlas; overrides --sort
  uint32_t atlas_gutter = specula::render::AtlasSettings{}.gutter;
  bool compare = false;
  std::vector<std::string> texture_compression;  // compare these settings (docs/compression.md)
  std::string texture_cache;                      // their cache; empty: a fresh temporary folder
  std::string probe_faces = "per-face";
  std::string probe_culling = "on";
  std::string probe_lod = "on";
  uint32_t msaa = 1;
  std::string shader_variants = "on";
  bool json = false;
  uint32_t width = 960, height = 540;
  specula::cli::BudgetArgs budget;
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

// The direct warp's bound: null where it has no bound (an edge at 90 degrees or more).

nlohmann::json probe_json(const specula::render::ProbeReport& p) {
  nlohmann::json j = {{"name", p.name},
          {"mapping", std::string(specula::envmap::mapping_name(p.mapping))},
          {"size", p.size},
          {"faces_rendered", p.faces_rendered},
          {"passes", p.passes},
          {"converted", p.converted},
          {"traced", p.traced},
          {"trace_ms", p.trace_ms},
          {"triangles_submitted", p.triangles_submitted},
          {"triangles_in_range", p.triangles_in_range},
          {"gpu_ms", p.gpu_ms},
          {"memory_bytes", p.memory_bytes}};
  if (p.mapping == specula::envmap::Mapping::DualParaboloid && (p.paraboloid_direct || p.paraboloid_bound)) {
    nlohmann::json dp = {{"method", p.paraboloid_direct ? "direct" : "from_cube"}};
    if (p.paraboloid_bound) {
      dp["largest_edge_degrees"] = p.paraboloid_bound->edge_radians * 180.0 / M_PI;
      dp["error_bound_texels"] = specula::profile::finite_or_null(p.paraboloid_bound->error_texels);
      dp["tolerance_texels"] = specula::frame::kParaboloidWarpToleranceTexels;
    }
    j["paraboloid"] = dp;
  }
  if (p.traced) {
    j["tracer_update"] = specula::render::scene_update_name(p.tracer_update.kind);
    j["tracer_update_ms"] = p.tracer_update.milliseconds;
  }
  return j;
}

nlohmann::json comparison_json(const std::vector<specula::profile::StrategyResult>& results) {
  nlohmann::json strategies = nlohmann::json::array();
  const specula::profile::StrategyResult* none = nullptr;
  for (const auto& r : results)
    if (r.batching == specula::render::Batching::None) none = &r;
  // How many times fewer (counts) or faster (times) than none: none / this.
  auto ratio = [](double base, double value) { return value > 0 ? base / value : 0.0; };
  for (const auto& r : results) {
    nlohmann::json j = {{"batching", std::string(specula::render::to_string(r.batching))},
                        {"draws", r.draws}, {"pipelines", r.pipelines}, {"bind_groups", r.bind_groups},
                        {"textures", r.textures}, {"record_ms", r.record_ms}, {"gpu_ms", r.gpu_ms},
                        {"frame_ms", r.frame_ms}, {"atlas_pages", r.atlas_pages}, {"atlas_bytes", r.atlas_bytes}};
    if (none)
      j["ratio_to_none"] = {{"draws", ratio(none->draws, r.draws)}, {"pipelines", ratio(none->pipelines, r.pipelines)},
                            {"bind_groups", ratio(none->bind_groups, r.bind_groups)},
                            {"textures", ratio(none->textures, r.textures)},
                            {"record_ms", ratio(none->record_ms, r.record_ms)}, {"gpu_ms", ratio(none->gpu_ms, r.gpu_ms)},
                            {"frame_ms", ratio(none->frame_ms, r.frame_ms)}};
    strategies.push_back(j);
  }
  return strategies;
}

int run_compare(const ProfileArgs& args, const specula::render::RenderOptions& base) {
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "profile"});
  specula::render::RenderOptions options = base;
  options.atlas.gutter = args.atlas_gutter;
  const auto results = specula::profile::compare_batching(
      device, queue, args.scene,
      {.frames = args.frames, .width = args.width, .height = args.height, .base = options,
       .progress = [](const std::string& line) { fmt::print(stderr, "profile --compare: {}\n", line); }});
  const nlohmann::json strategies = comparison_json(results);
  if (args.json) {
    fmt::print("{}\n", nlohmann::json{{"scene", args.scene}, {"adapter", adapter.info().name}, {"width", args.width},
                                      {"height", args.height}, {"frames", args.frames},
                                      {"load_average", specula::load_average_1min()}, {"strategies", strategies}}.dump(2));
    return 0;
  }
  fmt::print("{} on {}, {}x{}, medians of frames 1..{}, load average {:.2f}\n", args.scene, adapter.info().name,
             args.width, args.height, args.frames - 1, specula::load_average_1min());
  fmt::print("{:>8} {:>8} {:>9} {:>11} {:>8} {:>10} {:>8} {:>9}\n", "batching", "draws", "pipelines", "bind groups",
             "textures", "record ms", "gpu ms", "frame ms");
  for (const auto& s : strategies)
    fmt::print("{:>8} {:>8.0f} {:>9.0f} {:>11.0f} {:>8.0f} {:>10.3f} {:>8.3f} {:>9.3f}\n", s["batching"].get<std::string>(),
               s["draws"].get<double>(), s["pipelines"].get<double>(), s["bind_groups"].get<double>(),
               s["textures"].get<double>(), s["record_ms"].get<double>(), s["gpu_ms"].get<double>(),
               s["frame_ms"].get<double>());
  return 0;
}

specula::scene::TextureCompression parse_texture_compression(const std::string& name) {
  const auto c = specula::scene::value_named<specula::scene::TextureCompression>(
      specula::scene::kTextureCompressionNames, name);
  if (!c) throw CLI::ValidationError("--texture-compression", "unknown setting " + name);
  return *c;
}

int run_texture_comparison(const ProfileArgs& args, const specula::render::RenderOptions& options) {
  // Frame 0 prepares (and encodes) the textures; the medians are of the frames after it.
  if (args.frames < 2) throw CLI::ValidationError("--frames", "--texture-compression needs at least 2 frames");
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "profile"});
  specula::profile::TextureComparisonOptions o{.frames = args.frames, .width = args.width, .height = args.height,
                                               .base = options, .settings = {}, .cache_folder = args.texture_cache,
                                               .progress = [](const std::string& line) {
                                                 fmt::print(stderr, "profile --texture-compression: {}\n", line);
                                               }};
  for (const std::string& name : args.texture_compression) o.settings.push_back(parse_texture_compression(name));
  const auto results = specula::profile::compare_texture_compression(device, queue, args.scene, o);
  nlohmann::json settings = nlohmann::json::array();
  for (const auto& r : results) {
    for (const std::string& note : r.notes) fmt::print(stderr, "profile --texture-compression: {}\n", note);
    settings.push_back({{"compression", std::string(specula::scene::name_of(specula::scene::kTextureCompressionNames, r.compression))},
                        {"texture_bytes", r.texture_bytes}, {"atlas_bytes", r.atlas_bytes}, {"gpu_ms", r.gpu_ms}, {"frame_ms", r.frame_ms},
                        {"psnr_db", specula::profile::finite_or_null(r.psnr_db)},
                        {"first_load_ms", r.first_load_ms}, {"second_load_ms", r.second_load_ms},
                        {"textures_encoded", r.textures_encoded}, {"cache_hits", r.cache_hits},
                        {"kept_uncompressed", r.kept_uncompressed}, {"second_load_encoded", r.second_load_encoded}});
  }
  if (args.json) {
    fmt::print("{}\n", nlohmann::json{{"scene", args.scene}, {"adapter", adapter.info().name}, {"width", args.width},
                                      {"height", args.height}, {"frames", args.frames},
                                      {"load_average", specula::load_average_1min()},
                                      {"texture_compression", settings}}.dump(2));
    return 0;
  }
  fmt::print("{} on {}, {}x{}, medians of frames 1..{}, load average {:.2f}\n", args.scene, adapter.info().name,
             args.width, args.height, args.frames - 1, specula::load_average_1min());
  fmt::print("{:>11} {:>13} {:>8} {:>9} {:>9} {:>13} {:>14} {:>9} {:>12} {:>14}\n", "compression", "texture bytes",
             "gpu ms", "frame ms", "PSNR dB", "first load ms", "second load ms", "encoded", "uncompressed",
             "second encoded");
  for (const auto& r : results)
    fmt::print("{:>11} {:>13} {:>8.3f} {:>9.3f} {:>9.2f} {:>13.1f} {:>14.1f} {:>9} {:>12} {:>14}\n",
               specula::scene::name_of(specula::scene::kTextureCompressionNames, r.compression), r.texture_bytes, r.gpu_ms,
               r.frame_ms, r.psnr_db, r.first_load_ms, r.second_load_ms, r.textures_encoded, r.kept_uncompressed,
               r.second_load_encoded);
  return 0;
}

int run_profile(const ProfileArgs& args) {
  if (args.batching == "bindless") {  // not built: say what the device lacks for it
    specula::gpu::Instance instance;
    const specula::gpu::Adapter adapter = instance.request_adapter();
    auto [device, queue] = adapter.request_device({.label = "profile"});
    throw std::runtime_error(specula::render::bindless_refusal(adapter.info().name, device.features()));
  }
  const SortMode sort = specula::render::parse_sort_mode(args.sort);
  specula::render::RenderOptions options{
      .msaa = args.msaa,
      .sort = sort,
      .probe_faces = args.probe_faces == "multiview" ? specula::render::ProbeFaces::Multiview
                                                     : specula::render::ProbeFaces::PerFace,
      .probe_culling = args.probe_culling == "on",
      .probe_lod = args.probe_lod == "on",
      .shader_variants = args.shader_variants == "on",
      .read_back = false};
  if (args.compare) return run_compare(args, options);
  if (!args.batching.empty()) specula::render::apply_batching(specula::render::parse_batching(args.batching), options);
  options.atlas.gutter = args.atlas_gutter;
  if (!args.texture_compression.empty()) return run_texture_comparison(args, options);
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "profile"});
  const std::vector<specula::profile::ProbeChoice> choices = specula::cli::choose_budgeted_probes(
      device, queue, {.scene = args.scene, .adapter = adapter.info().name, .width = args.width, .height = args.height},
      args.budget, options);
  specula::render::SceneSession session(device, queue, args.scene,
                                        {.width = args.width, .height = args.height,
                                         .probe_overrides = specula::profile::overrides_of(choices)});
  specula::profile::TracedProbes traced_probes;  // for probes with "render": "traced"
  options.probe_texels = &traced_probes;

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
                      {"materials", s.materials}, {"surface_pipelines", s.surface_pipelines},
                      {"atlas_pages", s.atlas_pages}, {"atlas_bytes", s.atlas_bytes},
                      {"texture_bytes", s.texture_bytes},
                      {"prepare_ms", s.cpu_prepare_ms}, {"queue_ms", s.cpu_queue_ms},
                      {"probes_ms", s.cpu_probes_ms}, {"record_ms", s.cpu_record_ms}, {"gpu_time_ms", gpu_ms},
                      {"passes", passes},
                      {"probes", probes}});
  }
  if (args.json) {
    fmt::print("{}\n", nlohmann::json{{"scene", args.scene}, {"adapter", adapter.info().name}, {"sort", args.sort},
                                      {"batching", args.batching.empty() ? (args.sort == "none" ? "none" : "sorted")
                                                                         : args.batching},
                                      {"probe_faces", args.probe_faces}, {"probe_culling", args.probe_culling},
                                      {"probe_lod", args.probe_lod}, {"msaa", args.msaa},
                                      {"shader_variants", args.shader_variants},
                                      {"width", args.width}, {"height", args.height}, {"frames", frames},
                                      {"probe_choices", specula::cli::choices_json(choices)}}.dump(2));
    return 0;
  }
  specula::cli::print_choices(stdout, choices);
  fmt::print("{} on {}, sort {}, probes {} (culling {}, lod {}), {}x{}, msaa {}, shader variants {}\n", args.scene,
             adapter.info().name, args.sort, args.probe_faces, args.probe_culling, args.probe_lod, args.width, args.height,
             args.msaa, args.shader_variants);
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
  cmd->add_option("--batching", args->batching,
                  "none (scene order), sorted (sort keys) or atlas (atlas pages, batched draws); overrides --sort; "
                  "bindless says what the device lacks for it")
      ->check(CLI::IsMember({"none", "sorted", "atlas", "bindless"}));
  cmd->add_option("--atlas-gutter", args->atlas_gutter, "Atlas gutter in texels (0 or a power of two)")
      ->check(CLI::IsMember({0u, 1u, 2u, 4u, 8u, 16u, 32u}))->capture_default_str();
  CLI::Option* compare = cmd->add_flag("--compare", args->compare,
                "Run every batching strategy on the same frames and print each one's medians (docs/atlases.md)");
  CLI::Option* textures = cmd->add_option("--texture-compression", args->texture_compression,
                  "Compare texture compression settings (none, auto, bc1, bc3, bc4, bc5, bc7; comma-separated, the first "
                  "is the PSNR reference) on the same frames (docs/compression.md)")
      ->delimiter(',')->check(CLI::IsMember({"none", "auto", "bc1", "bc3", "bc4", "bc5", "bc7"}))->excludes(compare);
  cmd->add_option("--texture-cache", args->texture_cache,
                  "With --texture-compression: the encoded-texture cache (default: a fresh temporary folder)")
      ->needs(textures);
  cmd->add_option("--probe-faces", args->probe_faces, "Cube probe faces: per-face (one pass each) or multiview (one pass)")
      ->check(CLI::IsMember({"per-face", "multiview"}))->capture_default_str();
  cmd->add_option("--probe-culling", args->probe_culling, "Per-face frustum and cluster culling of probe passes")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd->add_option("--probe-lod", args->probe_lod, "Levels of detail in probe passes (off: full detail, to compare)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd->add_option("--msaa", args->msaa, "Samples per pixel of the camera pass (4: multisampled, resolved; probe passes take 1)")
      ->check(CLI::IsMember({1u, 4u}))->capture_default_str();
  cmd->add_option("--shader-variants", args->shader_variants,
                  "Surface pipelines specialized per material features and light count (off: one uber-shader; same images)")
      ->check(CLI::IsMember({"on", "off"}))->capture_default_str();
  cmd->add_option("--width", args->width, "Image width")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_option("--height", args->height, "Image height")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_flag("--json", args->json, "Print JSON (docs/commands/profile.md)");
  specula::cli::add_budget_options(cmd, args->budget);
  cmd->callback([args, &exit_code] { exit_code = run_profile(*args); });
});

}  // namespace
