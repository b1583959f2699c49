#include "envmap/resample.h"

#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <mutex>

#include "envmap/map_directions.h"

namespace specula::envmap {

namespace {

uint64_t mix(uint64_t z) {  // SplitMix64 finaliser
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

struct TexelRandom {
  uint64_t state;
  double next() {
    state += 0x9E3779B97F4A7C15ull;
    return double(mix(state) >> 11) * 0x1.0p-53;
  }
};

// Solid angle per unit uv area at uv: |∂d/∂u × ∂d/∂v| by central differences of `step`.
double density(Mapping mapping, int layer, const glm::dvec2& uv, const glm::dvec2& step) {
  const glm::dvec3 du = inverse(mapping, layer, uv + glm::dvec2(step.x, 0)) - inverse(mapping, layer, uv - glm::dvec2(step.x, 0));
  const glm::dvec3 dv = inverse(mapping, layer, uv + glm::dvec2(0, step.y)) - inverse(mapping, layer, uv - glm::dvec2(0, step.y));
  return glm::length(glm::cross(du, dv)) / (4.0 * step.x * step.y);
}

// How many rows between progress reports; the callback is cheap but serialised.
constexpr int kProgressRowStride = 16;

}  // namespace

EnvMap resample(const Radiance& radiance, int channels, Mapping target, int size, const ResampleOptions& options) {
  EnvMap out = make_envmap(target, size, channels);
  out.world_to_map = options.world_to_map;
  const glm::mat3 map_to_world = glm::transpose(options.world_to_map);
  const int w = out.width(), h = out.height(), s = std::max(1, options.samples);
  const int layers = int(out.layers.size());
  const glm::dvec2 stratum(1.0 / (double(w) * s), 1.0 / (double(h) * s));
  std::atomic<int> rows_done{0};
  std::mutex progress_mutex;

  tbb::parallel_for(0, layers * h, [&](int row) {
    const int layer = row / h, j = row % h;
    Image& image = out.layers[size_t(layer)];
    for (int i = 0; i < w; ++i) {
      TexelRandom rng{mix(options.seed ^ (uint64_t(layer) << 56) ^ (uint64_t(j) << 28) ^ uint64_t(i))};
      glm::dvec4 weighted(0), plain(0);
      double total_weight = 0;
      for (int b = 0; b < s; ++b)
        for (int a = 0; a < s; ++a) {
          const glm::dvec2 cell((double(i) * s + a) * stratum.x, (double(j) * s + b) * stratum.y);
          const glm::dvec2 uv = cell + glm::dvec2(rng.next(), rng.next()) * stratum;
          const double weight = density(target, layer, cell + 0.5 * stratum, 0.5 * stratum);
          const glm::vec3 local = inverse(target, layer, glm::vec2(uv));
          const glm::dvec4 value(radiance(map_to_world * local));
          weighted += weight * value;
          plain += value;
          total_weight += weight;
        }
      // Degenerate strata (outside a disc map's disc everything is the rim point): plain mean.
      const glm::dvec4 mean = total_weight > 0 ? weighted / total_weight : plain / double(s * s);
      float* px = image.at(i, j);
      for (int c = 0; c < std::min(channels, 4); ++c) px[c] = float(mean[c]);
    }
    const int done = ++rows_done;
    if (options.progress && done % kProgressRowStride == 0) {
      std::lock_guard lock(progress_mutex);
      options.progress(double(done) / (layers * h));
    }
  });
  if (options.progress) options.progress(1.0);
  return out;
}

EnvMap resample(const EnvMap& source, Mapping target, int size, const ResampleOptions& options) {
  return resample([&](const glm::vec3& d) { return sample(source, d); }, source.channels(), target, size, options);
}

double equirect_relative_rms(const Image& reference, const Image& test) {
  double difference = 0, energy = 0;
  const int channels = std::min(reference.channels, test.channels);
  for (int y = 0; y < reference.height; ++y) {
    const double weight = std::sin((y + 0.5) / reference.height * 3.14159265358979323846);
    for (int x = 0; x < reference.width; ++x)
      for (int c = 0; c < channels; ++c) {
        const double a = reference.at(x, y)[c], b = test.at(x, y)[c];
        difference += weight * (a - b) * (a - b);
        energy += weight * a * a;
      }
  }
  return energy > 0 ? std::sqrt(difference / energy) : 0.0;
}

}  // namespace specula::envmap
