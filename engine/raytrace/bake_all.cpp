#include "raytrace/bake_all.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <numeric>
#include <stdexcept>

#include "envmap/envmap_io.h"

namespace specula::raytrace {
namespace {

int parse_int(std::string_view text, std::string_view whole) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || text.empty())
    throw std::invalid_argument(fmt::format("shard '{}': '{}' is not an integer", whole, text));
  return value;
}

}  // namespace

Shard parse_shard(std::string_view text) {
  const size_t slash = text.find('/');
  if (slash == std::string_view::npos) throw std::invalid_argument(fmt::format("shard '{}': expected i/n, e.g. 0/3", text));
  const Shard shard{parse_int(text.substr(0, slash), text), parse_int(text.substr(slash + 1), text)};
  if (shard.count < 1) throw std::invalid_argument(fmt::format("shard '{}': n must be at least 1", text));
  if (shard.index < 0 || shard.index >= shard.count)
    throw std::invalid_argument(fmt::format("shard '{}': i must be in 0..{} (0-based)", text, shard.count - 1));
  return shard;
}

std::vector<size_t> probes_of_shard(const std::vector<frame::ProbeData>& probes, const Shard& shard) {
  std::vector<size_t> order(probes.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return probes[a].name < probes[b].name; });
  std::vector<size_t> mine;
  for (size_t k = size_t(shard.index); k < order.size(); k += size_t(shard.count)) mine.push_back(order[k]);
  return mine;
}

std::filesystem::path probe_file(const std::filesystem::path& directory, const std::string& probe_name) {
  std::string name = probe_name.empty() ? std::string("probe") : probe_name;
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) c = '_';
  return directory / (name + ".exr");
}

std::vector<std::filesystem::path> bake_all(const FrameTracer& tracer, const std::filesystem::path& directory,
                                            const Shard& shard, const BakeAllOptions& options) {
  std::filesystem::create_directories(directory);
  const auto& probes = tracer.frame().probes;
  std::vector<std::filesystem::path> written;
  // Probes of one mapping and size trace the same directions: build them once (bake_probe.h), and
  // their sky too when more than one probe reuses it.
  const auto options_of = [&](const frame::ProbeData& probe) {
    const envmap::Mapping mapping = options.mapping_override.value_or(probe.probe.mapping);
    return BakeOptions{.mapping = mapping,
                       .size = options.size_override > 0 ? options.size_override : probe.probe.size,
                       .spp = options.spp,
                       .threads = options.threads,
                       .progress = options.progress,
                       .label = "bake " + probe.name,
                       .world_from_map = map_frame(tracer.frame(), mapping)};
  };
  const std::vector<size_t> mine = probes_of_shard(probes, shard);
  std::vector<BakeRays> shared_rays;
  for (size_t index : mine) {
    const BakeOptions bake = options_of(probes[index]);
    auto rays = std::find_if(shared_rays.begin(), shared_rays.end(), [&](const BakeRays& r) { return r.fits(tracer.tracer(), bake); });
    if (rays == shared_rays.end()) {
      const auto sharing = std::count_if(mine.begin(), mine.end(), [&](size_t other) {
        const BakeOptions o = options_of(probes[other]);
        return o.mapping == bake.mapping && o.size == bake.size;
      });
      rays = shared_rays.emplace(shared_rays.end(), tracer.tracer(), bake,
                                 sharing > 1 ? BakeRays::Sky::Cached : BakeRays::Sky::OnEscape);
    }
    const envmap::EnvMap map = bake_probe(tracer.tracer(), placement_of(tracer.frame(), index), bake, *rays);
    const std::filesystem::path file = probe_file(directory, probes[index].name);
    envmap::save_envmap(file, map);
    written.push_back(file);
  }
  return written;
}

}  // namespace specula::raytrace
