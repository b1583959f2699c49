#include "envmap/error_map.h"

#include <cmath>
#include <string>

#include "envmap/envmap_io.h"
#include "envmap/legend.h"
#include "envmap/map_directions.h"
#include "envmap/reference_pattern.h"
#include "envmap/sweep.h"

namespace specula::envmap {

namespace {

constexpr int kTitleHeight = 20;
constexpr int kLegendHeight = 40;
constexpr int kMargin = 8;
constexpr double kPi = 3.14159265358979323846;

glm::vec3 latlong_direction(int x, int y, int w, int h) {
  return inverse(Mapping::Equirect, 0, glm::vec2((x + 0.5f) / w, (y + 0.5f) / h));
}

double log_position(double value, int log_min, int log_max) {
  const double l = std::log10(std::max(value, 1e-30));
  return (l - log_min) / (log_max - log_min);
}

}  // namespace

Image render_error_map(Mapping mapping, int size, const Radiance& reference, ErrorMapReport& report) {
  const int pw = kErrorMapPanelWidth, ph = pw / 2;
  const int panel_block = kTitleHeight + ph + kLegendHeight;
  Image out(pw + 2 * kMargin, 2 * panel_block + 2 * kMargin, 3);
  const glm::vec3 white(1.0f);

  ResampleOptions options;
  const EnvMap map = resample(reference, 4, mapping, size, options);
  double mean_reference = 0, weight_sum = 0;
  for (int y = 0; y < ph; ++y)
    for (int x = 0; x < pw; ++x) {
      const double w = std::sin((y + 0.5) / ph * kPi);
      mean_reference += w * glm::length(glm::vec3(reference(latlong_direction(x, y, pw, ph))));
      weight_sum += w;
    }
  mean_reference /= weight_sum;

  double squared = 0;
  report = {};
  for (int y = 0; y < ph; ++y)
    for (int x = 0; x < pw; ++x) {
      const glm::vec3 d = latlong_direction(x, y, pw, ph);
      const double roundtrip = roundtrip_error_rad(mapping, d);
      const double resampling = glm::length(glm::vec3(sample(map, d) - reference(d))) / mean_reference;
      report.max_roundtrip_error_rad = std::max(report.max_roundtrip_error_rad, roundtrip);
      report.resampling_max_relative = std::max(report.resampling_max_relative, resampling);
      squared += std::sin((y + 0.5) / ph * kPi) * resampling * resampling;
      fill_rect(out, kMargin + x, kMargin + kTitleHeight + y, 1, 1,
                error_colour(log_position(roundtrip, kRoundtripLogMin, kRoundtripLogMax)));
      fill_rect(out, kMargin + x, kMargin + panel_block + kTitleHeight + y, 1, 1,
                error_colour(log_position(resampling, kResamplingLogMin, kResamplingLogMax)));
    }
  report.resampling_relative_rms = std::sqrt(squared / weight_sum);

  const std::string name(mapping_name(mapping));
  draw_text(out, kMargin, kMargin + 2, name + ": round trip error (rad)", 2, white);
  draw_text(out, kMargin, kMargin + panel_block + 2, name + " " + std::to_string(size) + ": resampling error (relative)", 2, white);
  const int bar_w = pw - 80;
  draw_log_colour_bar(out, kMargin + 40, kMargin + kTitleHeight + ph + 6, bar_w, 10, kRoundtripLogMin, kRoundtripLogMax);
  draw_log_colour_bar(out, kMargin + 40, kMargin + panel_block + kTitleHeight + ph + 6, bar_w, 10, kResamplingLogMin,
                      kResamplingLogMax);
  return out;
}

ErrorMapReport write_error_map(Mapping mapping, int size, const std::filesystem::path& output,
                               const std::filesystem::path& reference_path) {
  ErrorMapReport report;
  Image picture;
  if (reference_path.empty()) {
    picture = render_error_map(mapping, size, reference_pattern, report);
  } else {
    const EnvMap reference = load_envmap(reference_path, Mapping::Equirect);
    picture = render_error_map(mapping, size, [&](const glm::vec3& d) { return sample(reference, d); }, report);
  }
  save_image(output, picture, Encoding::Srgb);
  return report;
}

}  // namespace specula::envmap
