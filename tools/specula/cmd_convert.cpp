// specula convert: resample an environment map from one mapping into another
// (docs/commands/convert.md). Area-correct S×S jittered samples per output texel (engine/envmap/resample.h).
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "command_registry.h"
#include "core/error.h"
#include "envmap/envmap_io.h"
#include "envmap/resample.h"

namespace {

using specula::envmap::CubeLayout;
using specula::envmap::Mapping;

struct ConvertOptions {
  std::string input, output, from, to, cube_layout;
  int size = 256;
  int samples = 4;
  uint64_t seed = 1;
};

// Only runs that take a while report progress, so scripts and tests stay quiet.
constexpr double kProgressMinimumSamples = 2e7;

Mapping parse_mapping_option(const std::string& option, const std::string& name) {
  const auto m = specula::envmap::parse_mapping(name);
  if (!m) throw specula::InputError(option, fmt::format("unknown mapping '{}' (one of {})", name, specula::envmap::mapping_names()));
  return *m;
}

std::optional<CubeLayout> parse_layout(const std::string& name) {
  if (name.empty()) return std::nullopt;
  if (name == "subimages") return CubeLayout::Subimages;
  if (name == "cross") return CubeLayout::HorizontalCross;
  if (name == "files") return CubeLayout::SixFiles;
  throw specula::InputError("--cube-layout", fmt::format("unknown layout '{}' (subimages, cross, files)", name));
}

int run_convert(const ConvertOptions& o) {
  const Mapping from = parse_mapping_option("--from", o.from), to = parse_mapping_option("--to", o.to);
  const auto layout = parse_layout(o.cube_layout);
  const auto source = specula::envmap::load_envmap(o.input, from);
  const auto extent = specula::envmap::layer_extent(to, o.size);
  const double work = double(extent.width) * extent.height * specula::envmap::layer_count(to) * o.samples * o.samples;

  specula::envmap::ResampleOptions options;
  options.samples = o.samples;
  options.seed = o.seed;
  int last_percent = -1;
  if (work >= kProgressMinimumSamples)
    options.progress = [&last_percent](double done) {
      const int percent = int(done * 100);
      if (percent / 10 != last_percent / 10) std::fprintf(stderr, "convert: %3d%%\n", percent);
      last_percent = percent;
    };
  const auto start = std::chrono::steady_clock::now();
  const auto result = specula::envmap::resample(source, to, o.size, options);
  specula::envmap::save_envmap(o.output, result, layout);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s (%s) -> %s (%s, %dx%d x%d layers, %dx%d samples) in %.2f s\n", o.input.c_str(), o.from.c_str(),
              o.output.c_str(), o.to.c_str(), extent.width, extent.height, specula::envmap::layer_count(to),
              o.samples, o.samples, seconds);
  return 0;
}

const specula::cli::SpeculaCommand kConvert([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("convert", "Resample an environment map into another mapping");
  auto o = std::make_shared<ConvertOptions>();
  cmd->add_option("IN", o->input, "Input image (cube: 6-subimage EXR, 4:3 cross or NAME_px.. files)")->required();
  cmd->add_option("-o,--output", o->output, "Output image")->required();
  cmd->add_option("--from", o->from, "Mapping of the input")->required();
  cmd->add_option("--to", o->to, "Mapping of the output")->required();
  cmd->add_option("--size", o->size, "Output size N (layers N×N, panoramas 2N×N)")->check(CLI::Range(1, 16384));
  cmd->add_option("--samples", o->samples, "S: S×S jittered samples per output texel")->check(CLI::Range(1, 64));
  cmd->add_option("--seed", o->seed, "Seed of the jitter");
  cmd->add_option("--cube-layout", o->cube_layout, "Cube output: subimages (default for .exr), cross, files");
  cmd->callback([o, &exit_code] { exit_code = run_convert(*o); });
});

}  // namespace
