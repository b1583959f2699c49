// specula mappings: measure the environment-map parameterizations (docs/commands/mappings.md).
//   --stats [--size N] [--json]   sampling statistics per mapping (engine/envmap/stats.h)
//   --sweep                       special directions whose round trip fails (engine/envmap/sweep.h)
//   --error-map MAPPING --size N -o FILE   lat-long picture of round-trip and resampling error
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command_registry.h"
#include "core/error.h"
#include "envmap/direction.h"
#include "envmap/error_map.h"
#include "envmap/stats.h"
#include "envmap/sweep.h"

namespace {

using specula::envmap::Mapping;

struct MappingsOptions {
  bool stats = false;
  bool sweep = false;
  bool json = false;
  int size = specula::envmap::kDefaultStatsSize;
  std::string error_map;
  std::string output;
  std::string reference;
};

int print_stats(const MappingsOptions& o) {
  nlohmann::json all = nlohmann::json::array();
  if (!o.json)
    std::printf("%-17s %12s %14s %14s %10s %16s\n", "mapping", "solid_angle", "(extrapolated)", "max_anisotropy",
                "texel_use", "max_roundtrip_rad");
  for (Mapping m : specula::envmap::kAllMappings) {
    const auto s = specula::envmap::compute_stats(m, o.size);
    if (o.json) {
      all.push_back({{"mapping", std::string(mapping_name(m))},
                     {"size", s.size},
                     {"solid_angle_ratio", s.solid_angle_ratio},
                     {"solid_angle_ratio_extrapolated", s.solid_angle_ratio_extrapolated},
                     {"max_anisotropy", s.max_anisotropy},
                     {"texel_use", s.texel_use},
                     {"max_roundtrip_error_rad", s.max_roundtrip_error_rad}});
    } else {
      std::printf("%-17s %12.4f %14.4f %14.4f %10.4f %16.3g\n", std::string(mapping_name(m)).c_str(),
                  s.solid_angle_ratio, s.solid_angle_ratio_extrapolated, s.max_anisotropy, s.texel_use,
                  s.max_roundtrip_error_rad);
    }
  }
  if (o.json) std::printf("%s\n", all.dump(2).c_str());
  return 0;
}

int print_sweep() {
  using namespace specula::envmap;
  int mismatches = 0;
  for (Mapping m : kAllMappings) {
    int failures = 0;
    for (const auto& s : special_directions()) {
      if (!specula::envmap::is_direction(s.vector)) continue;
      const double error = roundtrip_error_rad(m, s.vector);
      const bool failed = error > kRoundtripFailureRad;
      const bool documented = in_documented_singular_set(m, s.vector);
      mismatches += failed != documented;
      if (failed) {
        ++failures;
        std::printf("%-17s %-34s round trip %.4g rad%s\n", std::string(mapping_name(m)).c_str(), s.name.c_str(),
                    error, documented ? "" : "  (NOT in the documented singular set)");
      }
    }
    if (failures == 0) std::printf("%-17s no special direction fails\n", std::string(mapping_name(m)).c_str());
  }
  return mismatches == 0 ? 0 : 1;
}

const specula::cli::SpeculaCommand kMappings([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("mappings", "Measure the environment-map parameterizations");
  auto o = std::make_shared<MappingsOptions>();
  cmd->add_flag("--stats", o->stats, "Sampling statistics of every mapping");
  cmd->add_flag("--sweep", o->sweep, "Round trip of every special direction through every mapping");
  cmd->add_flag("--json", o->json, "Print --stats as a JSON array");
  cmd->add_option("--size", o->size, "Resolution N (layers N×N, panoramas 2N×N)")->check(CLI::Range(2, 8192));
  cmd->add_option("--error-map", o->error_map, "Paint the error map of this mapping");
  cmd->add_option("-o,--output", o->output, "Output image for --error-map");
  cmd->add_option("--reference", o->reference, "Lat-long environment for --error-map (default: built-in pattern)");
  cmd->callback([o, &exit_code] {
    if (!o->error_map.empty()) {
      const auto mapping = specula::envmap::parse_mapping(o->error_map);
      if (!mapping)
        throw specula::InputError("--error-map", fmt::format("unknown mapping '{}' (one of {})", o->error_map,
                                                             specula::envmap::mapping_names()));
      if (o->output.empty()) throw specula::InputError("--error-map", "needs -o FILE");
      const auto report = specula::envmap::write_error_map(*mapping, o->size, o->output, o->reference);
      std::printf("%s: round trip max %.3g rad, resampling relative RMS %.4f, max %.4f\n", o->output.c_str(),
                  report.max_roundtrip_error_rad, report.resampling_relative_rms, report.resampling_max_relative);
      exit_code = 0;
    } else if (o->sweep) {
      exit_code = print_sweep();
    } else if (o->stats) {
      exit_code = print_stats(*o);
    } else {
      throw specula::InputError("mappings", "say what to measure: --stats, --sweep or --error-map MAPPING");
    }
  });
});

}  // namespace
