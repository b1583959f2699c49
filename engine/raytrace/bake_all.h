#pragma once
// Baking every probe of a frame, split into shards that independent processes (array jobs, see
// docs/baking.md) run without talking to each other:
//   * probes are ordered by name, and shard i of n (0-based, "i/n") bakes the probes at positions
//     i, i + n, i + 2n, ... of that order;
//   * each probe goes to its own file DIR/NAME.exr, written atomically, so merging the shards is
//     collecting their files into one directory; a probe's bytes do not depend on the shard.
#include <filesystem>
#include <string_view>
#include <vector>

#include "raytrace/bake_probe.h"

namespace specula::raytrace {

struct Shard {
  int index = 0;  // 0 <= index < count
  int count = 1;
};

// "i/n" with 0 <= i < n; throws std::invalid_argument with the reason otherwise.
Shard parse_shard(std::string_view text);

// Indices into probes, in name order, of the probes shard `shard` bakes.
std::vector<size_t> probes_of_shard(const std::vector<frame::ProbeData>& probes, const Shard& shard);

// The file a probe bakes to: its name with every character outside [A-Za-z0-9._-] replaced by '_'.
std::filesystem::path probe_file(const std::filesystem::path& directory, const std::string& probe_name);

struct BakeAllOptions {
  int size_override = 0;  // 0: each probe's own size
  std::optional<envmap::Mapping> mapping_override;  // nullopt: each probe's own mapping
  uint32_t spp = 1;
  int threads = 0;
  bool progress = false;
};

// Bakes the shard's probes into `directory` (created if missing); returns the files written.
std::vector<std::filesystem::path> bake_all(const FrameTracer& tracer, const std::filesystem::path& directory,
                                            const Shard& shard, const BakeAllOptions& options);

}  // namespace specula::raytrace
