#pragma once
// The error map of a mapping, over the whole sphere in lat-long layout (docs/mappings.md):
//   top panel: round-trip angular error (radians) of forward-then-inverse in float, log scale;
//   bottom panel: resampling error, |sample(map) - reference| / mean |reference|, where map is the
//   reference resampled into the mapping at --size N (area-correct, 4×4 samples) and sampled
//   bilinearly; log scale. Each panel has a title and a colour bar with decade labels.
#include <filesystem>
#include <string>

#include "core/image.h"
#include "envmap/mapping.h"
#include "envmap/resample.h"

namespace specula::envmap {

struct ErrorMapReport {
  double max_roundtrip_error_rad = 0;
  double resampling_relative_rms = 0;  // solid-angle weighted over the sphere
  double resampling_max_relative = 0;
};

// Panel resolution (lat-long, 2:1) and colour-bar decades.
inline constexpr int kErrorMapPanelWidth = 512;
inline constexpr int kRoundtripLogMin = -8, kRoundtripLogMax = 0;
inline constexpr int kResamplingLogMin = -4, kResamplingLogMax = 0;

Image render_error_map(Mapping mapping, int size, const Radiance& reference, ErrorMapReport& report);

// `reference_path` empty: the built-in reference_pattern(); otherwise a lat-long image.
ErrorMapReport write_error_map(Mapping mapping, int size, const std::filesystem::path& output,
                               const std::filesystem::path& reference_path);

}  // namespace specula::envmap
