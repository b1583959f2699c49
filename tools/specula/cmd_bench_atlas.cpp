// specula bench-atlas [--rects FILE...] [--gutters 0,4] [--block-align] [--power-of-two] [--json]:
// how full our atlas packers (engine/atlas: maxrects, skyline) fill a page against stb_rect_pack,
// on the same rectangles in one run (docs/commands/bench-atlas.md, docs/atlas.md).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "atlas/occupancy_bench.h"
#include "atlas/rect_list_file.h"
#include "atlas/seeded_sets.h"
#include "bundled_scenes.h"
#include "command_registry.h"
#include "core/error.h"
#include "scene/gltf_import.h"
#include "scene/scene_file.h"

namespace {

namespace atlas = specula::atlas;
namespace fs = std::filesystem;

// The images of every glTF asset the bundled scenes name, each file once: the textures a renderer
// of those scenes would put in an atlas.
atlas::RectSet scene_textures_set() {
  std::vector<fs::path> scene_files;
  for (const auto& entry : fs::directory_iterator(bundled_scenes()))
    if (entry.path().extension() == ".json") scene_files.push_back(entry.path());
  std::sort(scene_files.begin(), scene_files.end());
  std::map<fs::path, bool> gltf_files;  // sorted, each once
  for (const fs::path& file : scene_files)
    for (const auto& [name, asset] : specula::scene::load_scene(file).description.assets)
      if (asset.kind == specula::scene::AssetKind::Gltf) gltf_files[asset.path] = true;
  atlas::RectSet set{"scene-textures", {}};
  for (const auto& [file, unused] : gltf_files)
    for (const auto& image : specula::scene::import_gltf(file, {.generate_mips = false}).images)
      set.sizes.push_back({uint32_t(image.width()), uint32_t(image.height())});
  return set;
}

nlohmann::json row_json(const atlas::OccupancyRow& r, size_t rects) {
  return {{"set", r.set},         {"rects", rects},        {"gutter", r.gutter},
          {"packer", r.packer},   {"occupancy", r.occupancy}, {"page_side", r.page_side},
          {"pack_ms", r.pack_ms}, {"points_above_stb", r.points_above_stb}, {"load_average", r.load_average}};
}

int run_bench_atlas(const std::vector<std::string>& files, const atlas::BenchConfig& config, bool json) {
  std::vector<atlas::RectSet> sets;
  for (const std::string& file : files) {
    atlas::RectSet set{file, atlas::read_rect_list(file, config.max_side)};
    if (set.sizes.empty()) throw specula::InputError(file, "no rectangles in the list");
    sets.push_back(std::move(set));
  }
  if (files.empty()) {
    sets = atlas::seeded_sets();
    sets.push_back(scene_textures_set());
  }
  std::map<std::string, size_t> counts;
  for (const auto& set : sets) counts[set.name] = set.sizes.size();
  const auto rows = atlas::run_occupancy_bench(sets, config, [&](const atlas::OccupancyRow& r) {
    fmt::print(stderr, "bench-atlas: {:<16} gutter {:<2} {:<14} occupancy {:6.2f}% page {:5} {:9.3f} ms\n", r.set, r.gutter,
               r.packer, 100 * r.occupancy, r.page_side, r.pack_ms);
  });
  if (json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : rows) out.push_back(row_json(r, counts[r.set]));
    fmt::print("{}\n", out.dump(2));
    return 0;
  }
  fmt::print("{:<16} {:>5} {:>6} {:<14} {:>9} {:>9} {:>9} {:>9}\n", "set", "rects", "gutter", "packer", "occupancy",
             "page_side", "pack_ms", "vs_stb");
  for (const auto& r : rows)
    fmt::print("{:<16} {:>5} {:>6} {:<14} {:>8.2f}% {:>9} {:>9.3f} {:>+8.2f}\n", r.set, counts[r.set], r.gutter, r.packer,
               100 * r.occupancy, r.page_side, r.pack_ms, r.points_above_stb);
  fmt::print("load average {:.2f}; vs_stb: occupancy points above stb_rect_pack on the same set and gutter\n",
             rows.empty() ? 0.0 : rows.back().load_average);
  return 0;
}

const specula::cli::SpeculaCommand kBenchAtlas([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("bench-atlas", "Compare atlas packers (maxrects, skyline) with stb_rect_pack: page occupancy and time");
  auto files = std::make_shared<std::vector<std::string>>();
  auto config = std::make_shared<atlas::BenchConfig>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("--rects", *files, "Rectangle lists, one 'width height' per line (default: the seeded sets and the bundled scenes' textures)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--gutters", config->gutters, "Gutters to measure, in texels")->delimiter(',')->check(CLI::Range(0u, 256u))->capture_default_str();
  cmd->add_flag("--block-align", config->block_align, "Positions and sizes on the 4x4 block grid");
  cmd->add_flag("--power-of-two", config->power_of_two, "Power-of-two page sides only");
  cmd->add_flag("--json", *json, "Print JSON: an array of {set, rects, gutter, packer, occupancy, page_side, pack_ms, ...}");
  cmd->callback([=, &exit_code] { exit_code = run_bench_atlas(*files, *config, *json); });
});

}  // namespace
