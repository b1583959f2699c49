// specula atlas-gutters SCENE.json -o DIR: what an atlas gutter buys against its memory
// (docs/commands/atlas-gutters.md, docs/atlases.md): PSNR against separate textures, error maps,
// memory and frame time per gutter size, and a chart.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

#include "command_registry.h"
#include "core/atomic_file.h"
#include "core/measurement.h"
#include "gpu/instance.h"
#include "profile/gutter_sweep.h"

namespace {

struct GutterArgs {
  std::string scene;
  std::string output;
  std::string gutters = "1,2,4,8,16,32";
  uint32_t width = 960, height = 540;
  uint32_t frames = 5;
  bool json = false;
};

std::vector<uint32_t> parse_gutters(const std::string& text) {
  std::vector<uint32_t> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const uint32_t g = uint32_t(std::stoul(item));
    if (g == 0 || (g & (g - 1)) != 0 || g > 64) throw CLI::ValidationError("--gutters", "each gutter is a power of two up to 64: " + item);
    out.push_back(g);
  }
  return out;
}

int run_atlas_gutters(const GutterArgs& args) {
  const std::filesystem::path dir = args.output;
  std::filesystem::create_directories(dir);
  specula::gpu::Instance instance;
  const specula::gpu::Adapter adapter = instance.request_adapter();
  auto [device, queue] = adapter.request_device({.label = "atlas-gutters"});
  const specula::profile::GutterSweep sweep = specula::profile::sweep_gutters(
      device, queue, args.scene,
      {.gutters = parse_gutters(args.gutters), .width = args.width, .height = args.height, .timed_frames = args.frames,
       .output_dir = dir, .progress = [](const std::string& line) { fmt::print(stderr, "atlas-gutters: {}\n", line); }});
  nlohmann::json results = nlohmann::json::array();
  for (const auto& r : sweep.results)
    results.push_back({{"gutter", r.gutter}, {"clamp_lod", r.clamp_lod}, {"psnr_db", r.psnr_db}, {"memory_ratio", r.memory_ratio},
                       {"atlas_bytes", r.atlas_bytes}, {"frame_ms", r.frame_ms}, {"error_map", r.error_map.filename().string()}});
  const nlohmann::json doc = {{"scene", args.scene}, {"adapter", adapter.info().name}, {"width", args.width},
                              {"height", args.height}, {"load_average", specula::load_average_1min()},
                              {"separate_frame_ms", sweep.separate_frame_ms}, {"texture_bytes", sweep.texture_bytes},
                              {"results", results}};
  specula::write_text_atomically(dir / "results.json", doc.dump(2) + "\n");
  specula::profile::plot_gutter_sweep(dir / "gutters.svg", sweep,
                                      fmt::format("{}: atlas against separate textures, {}x{}",
                                                  std::filesystem::path(args.scene).filename().string(), args.width, args.height));
  if (args.json) {
    fmt::print("{}\n", doc.dump(2));
    return 0;
  }
  fmt::print("{} on {}, {}x{}; separate textures {:.1f} MiB, {:.1f} ms per frame\n", args.scene, adapter.info().name,
             args.width, args.height, double(sweep.texture_bytes) / (1 << 20), sweep.separate_frame_ms);
  fmt::print("{:>7} {:>11} {:>9} {:>8} {:>9}\n", "gutter", "levels", "PSNR dB", "memory", "frame ms");
  for (const auto& r : sweep.results)
    fmt::print("{:>7} {:>11} {:>9.2f} {:>7.2f}x {:>9.1f}\n", r.gutter, r.clamp_lod ? "clamped" : "whole chain", r.psnr_db,
               r.memory_ratio, r.frame_ms);
  fmt::print("{}\n", (dir / "gutters.svg").string());
  return 0;
}

const specula::cli::SpeculaCommand kAtlasGutters([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("atlas-gutters", "Atlas frames against separate textures for each gutter size: PSNR, memory, time");
  auto args = std::make_shared<GutterArgs>();
  cmd->add_option("scene", args->scene, "Scene file (docs/scene-format.md)")->required();
  cmd->add_option("-o,--output", args->output, "Output directory: results.json, gutters.svg, error maps")->required();
  cmd->add_option("--gutters", args->gutters, "Gutter sizes, powers of two")->capture_default_str();
  cmd->add_option("--width", args->width, "Image width")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_option("--height", args->height, "Image height")->check(CLI::Range(1u, 8192u))->capture_default_str();
  cmd->add_option("--frames", args->frames, "Frames timed per configuration (after frame 0)")
      ->check(CLI::Range(1u, 1000u))->capture_default_str();
  cmd->add_flag("--json", args->json, "Print results.json");
  cmd->callback([args, &exit_code] { exit_code = run_atlas_gutters(*args); });
});

}  // namespace
