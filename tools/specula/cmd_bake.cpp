// specula bake SCENE.json --probe NAME -o PROBE.exr | --all --out DIR [--shard i/n]: probes baked
// by ray tracing along every texel direction of a mapping (docs/commands/bake.md, docs/baking.md).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "command_registry.h"
#include "core/error.h"
#include "envmap/envmap_io.h"
#include "frame/scene_frames.h"
#include "raytrace/bake_all.h"
#include "raytrace/frame_tracer.h"

namespace {

namespace rt = specula::raytrace;

struct BakeArgs {
  std::string scene, probe, output, out_dir, mapping, shard = "0/1";
  bool all = false;
  uint64_t frame = 0;
  int size = 0, threads = 0, max_depth = 4;
  uint32_t spp = 1;
};

std::optional<specula::envmap::Mapping> mapping_option(const std::string& name) {
  if (name.empty()) return std::nullopt;
  const auto m = specula::envmap::parse_mapping(name);
  if (!m) throw specula::InputError("--mapping", fmt::format("unknown mapping '{}' (one of {})", name, specula::envmap::mapping_names()));
  return m;
}

int bake_one(const BakeArgs& a, const rt::FrameTracer& tracer) {
  const auto& probes = tracer.frame().probes;
  const auto it = std::find_if(probes.begin(), probes.end(), [&](const auto& p) { return p.name == a.probe; });
  if (it == probes.end()) {
    std::string names;
    for (const auto& p : probes) names += (names.empty() ? "" : ", ") + p.name;
    throw specula::InputError(a.scene, fmt::format("no probe named '{}' (probes: {})", a.probe, names.empty() ? "none" : names));
  }
  const auto mapping = mapping_option(a.mapping).value_or(it->probe.mapping);
  const rt::BakeOptions options{.mapping = mapping,
                                .size = a.size > 0 ? a.size : it->probe.size,
                                .spp = a.spp,
                                .threads = a.threads,
                                .progress = true,
                                .label = "bake " + it->name,
                                .world_from_map = rt::map_frame(tracer.frame(), mapping)};
  specula::envmap::save_envmap(a.output, rt::bake_probe(tracer.tracer(), rt::placement_of(tracer.frame(), size_t(it - probes.begin())), options));
  std::printf("%s: probe %s (%s, size %d, %ux%u rays per texel) -> %s\n", a.scene.c_str(), it->name.c_str(),
              std::string(specula::envmap::mapping_name(options.mapping)).c_str(), options.size, a.spp, a.spp, a.output.c_str());
  return 0;
}

int run_bake(const BakeArgs& a) {
  if (a.all == !a.probe.empty()) throw specula::InputError("bake", "give either --probe NAME or --all");
  if (!a.all && a.output.empty()) throw specula::InputError("bake", "--probe needs -o PROBE.exr");
  if (a.all && a.out_dir.empty()) throw specula::InputError("bake", "--all needs --out DIR");
  rt::Shard shard;
  try {
    shard = rt::parse_shard(a.shard);
  } catch (const std::invalid_argument& e) {
    throw specula::InputError("--shard", e.what());
  }
  const auto mapping = mapping_option(a.mapping);
  const specula::frame::FrameData frame = specula::frame::load_frame(a.scene, {.frame = a.frame});
  const rt::FrameTracer tracer(frame, {.max_depth = a.max_depth});
  if (!a.all) return bake_one(a, tracer);
  const auto start = std::chrono::steady_clock::now();
  const auto files = rt::bake_all(tracer, a.out_dir, shard,
                                  {.size_override = a.size, .mapping_override = mapping, .spp = a.spp, .threads = a.threads, .progress = true});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: shard %d/%d baked %zu of %zu probes into %s in %.2f s\n", a.scene.c_str(), shard.index, shard.count,
              files.size(), frame.probes.size(), a.out_dir.c_str(), seconds);
  for (const auto& f : files) std::printf("  %s\n", f.string().c_str());
  return 0;
}

const specula::cli::SpeculaCommand kBake([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bake", "Bake probes by ray tracing every texel direction (Embree)");
  auto a = std::make_shared<BakeArgs>();
  cmd->add_option("SCENE", a->scene, "Scene file (scenes/*.json)")->required();
  cmd->add_option("--probe", a->probe, "Name of the probe entity to bake");
  cmd->add_option("-o,--output", a->output, "Output env map for --probe (EXR: linear radiance)");
  cmd->add_flag("--all", a->all, "Bake every probe (of this shard) into --out DIR/NAME.exr");
  cmd->add_option("--out", a->out_dir, "Output directory for --all");
  cmd->add_option("--shard", a->shard, "i/n: bake only shard i (0-based) of n, for array jobs")->capture_default_str();
  cmd->add_option("--mapping", a->mapping, "Mapping (default: the probe's): " + specula::envmap::mapping_names());
  cmd->add_option("--size", a->size, "Layer size N (default: the probe's)")->check(CLI::Range(1, 16384));
  cmd->add_option("--spp", a->spp, "S: S x S jittered rays per texel (1: the texel centre)")->check(CLI::Range(1u, 64u))->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all)")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option("--frame", a->frame, "Frame index (animation time = frame / 30 s)")->capture_default_str();
  cmd->add_option("--max-depth", a->max_depth, "Mirror bounces traced")->check(CLI::Range(0, 64))->capture_default_str();
  cmd->callback([a, &exit_code] { exit_code = run_bake(*a); });
});

}  // namespace
