#include "envmap/stats.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/safe_math.h"
#include "envmap/direction.h"
#include "envmap/map_directions.h"

namespace specula::envmap {

namespace {

// Van Oosterom–Strackee: tan(Ω/2) = a·(b×c) / (1 + a·b + b·c + c·a) for unit a, b, c; signed, so
// that a fan over a polygon that is not star-shaped from its apex still sums to the right area.
double signed_spherical_triangle_area(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const double numerator = glm::dot(a, glm::cross(b, c));
  const double denominator = 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a);
  return 2.0 * std::atan2(numerator, denominator);
}

// σ_max/σ_min of the 3×2 Jacobian [du dv], from its 2×2 Gram matrix.
double anisotropy(const glm::dvec3& du, const glm::dvec3& dv) {
  const double a = glm::dot(du, du), b = glm::dot(du, dv), c = glm::dot(dv, dv);
  const double mean = 0.5 * (a + c), spread = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  const double small = mean - spread;
  return small > 0 ? std::sqrt((mean + spread) / small) : std::numeric_limits<double>::infinity();
}

// Solid angle of texel (i, j): the spherical polygon through points along its boundary, as a fan
// of signed triangles around the texel centre's direction. The area of a region depends only on its
// boundary, so creases inside the texel (octahedral folds) cost nothing.
double boundary_polygon_area(Mapping mapping, int layer, int i, int j, const LayerExtent& e, int k) {
  const glm::dvec2 origin(double(i) / e.width, double(j) / e.height);
  const glm::dvec2 texel(1.0 / e.width, 1.0 / e.height);
  const glm::dvec2 walk[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const glm::dvec3 centre = inverse(mapping, layer, origin + 0.5 * texel);
  glm::dvec2 p = origin;
  glm::dvec3 previous = inverse(mapping, layer, p);
  double area = 0;
  for (const glm::dvec2& step : walk)
    for (int s = 0; s < k; ++s) {
      p += step * texel / double(k);
      const glm::dvec3 next = inverse(mapping, layer, p);
      area += signed_spherical_triangle_area(centre, previous, next);
      previous = next;
    }
  return std::abs(area);
}

// Texel edges are great-circle arcs for cube (gnomonic faces) and octahedral (each edge stays on
// one flat face), so their corners already give the exact area; the other mappings bend texel
// edges, worst at the disc maps' rim and the panoramas' poles. There the polygon's error falls as
// 1/k² with k points per edge, so Richardson's (4 A(2k) - A(k)) / 3 is refined until it settles.
constexpr double kAreaRelativeTolerance = 1e-6;
constexpr int kMaxEdgePoints = 64;

double texel_solid_angle(Mapping mapping, int layer, int i, int j, const LayerExtent& e) {
  double coarse = boundary_polygon_area(mapping, layer, i, j, e, 1);
  double estimate = coarse;
  for (int k = 2; k <= kMaxEdgePoints; k *= 2) {
    const double fine = boundary_polygon_area(mapping, layer, i, j, e, k);
    const double extrapolated = (4.0 * fine - coarse) / 3.0;
    const bool settled = std::abs(extrapolated - estimate) <= kAreaRelativeTolerance * extrapolated;
    estimate = extrapolated;
    coarse = fine;
    if (settled) break;
  }
  return estimate;
}

struct RowResult {
  double min_density = std::numeric_limits<double>::infinity();
  double max_density = 0;
  double max_anisotropy = 0;
  double max_roundtrip = 0;
  double solid_angle = 0;
  size_t used = 0;
};

// One pass over the texels; `everything` false computes only the solid-angle ratio.
MappingStats compute_texel_statistics(Mapping mapping, int size, bool everything) {
  const LayerExtent e = layer_extent(mapping, size);
  const int layers = layer_count(mapping);
  const double texel_area = 1.0 / (double(e.width) * e.height);
  std::vector<RowResult> rows(size_t(layers) * e.height);

  for (int layer = 0; layer < layers; ++layer) {
    tbb::parallel_for(0, e.height, [&](int j) {
      RowResult& row = rows[size_t(layer) * e.height + j];
      for (int i = 0; i < e.width; ++i) {
        const glm::dvec2 centre((i + 0.5) / e.width, (j + 0.5) / e.height);
        if (!uv_in_use(mapping, centre)) continue;
        ++row.used;
        if (everything) {
          // Round trip in float, as the engine runs it.
        const glm::vec3 d = inverse(mapping, layer, glm::vec2(centre));
        const MapCoord c = forward(mapping, d);
        row.max_roundtrip = std::max(row.max_roundtrip,
                                     angle_between(glm::dvec3(d), glm::dvec3(inverse(mapping, c.layer, c.uv))));
        }

        const double omega = texel_solid_angle(mapping, layer, i, j, e);
        row.solid_angle += omega;
        const bool whole = uv_in_use(mapping, {double(i) / e.width, double(j) / e.height}) &&
                           uv_in_use(mapping, {double(i + 1) / e.width, double(j) / e.height}) &&
                           uv_in_use(mapping, {double(i) / e.width, double(j + 1) / e.height}) &&
                           uv_in_use(mapping, {double(i + 1) / e.width, double(j + 1) / e.height});
        if (!whole) continue;
        const double density = omega / texel_area;
        row.min_density = std::min(row.min_density, density);
        row.max_density = std::max(row.max_density, density);
        if (!everything) continue;
        const double hu = 0.5 / e.width, hv = 0.5 / e.height;
        const glm::dvec3 du = inverse(mapping, layer, centre + glm::dvec2(hu, 0)) - inverse(mapping, layer, centre - glm::dvec2(hu, 0));
        const glm::dvec3 dv = inverse(mapping, layer, centre + glm::dvec2(0, hv)) - inverse(mapping, layer, centre - glm::dvec2(0, hv));
        row.max_anisotropy = std::max(row.max_anisotropy, anisotropy(du / (2 * hu), dv / (2 * hv)));
      }
    });
  }

  RowResult all;
  for (const RowResult& r : rows) {
    all.min_density = std::min(all.min_density, r.min_density);
    all.max_density = std::max(all.max_density, r.max_density);
    all.max_anisotropy = std::max(all.max_anisotropy, r.max_anisotropy);
    all.max_roundtrip = std::max(all.max_roundtrip, r.max_roundtrip);
    all.solid_angle += r.solid_angle;
    all.used += r.used;
  }
  MappingStats s;
  s.mapping = mapping;
  s.size = size;
  s.solid_angle_ratio = all.max_density / all.min_density;
  s.solid_angle_ratio_extrapolated = s.solid_angle_ratio;
  s.max_anisotropy = all.max_anisotropy;
  s.texel_use = double(all.used) / (double(layers) * e.width * e.height);
  s.max_roundtrip_error_rad = all.max_roundtrip;
  s.total_solid_angle = all.solid_angle;
  return s;
}

}  // namespace

MappingStats compute_stats(Mapping mapping, int size) {
  MappingStats s = compute_texel_statistics(mapping, size, true);
  if (size >= 4 && size % 2 == 0) {
    // Texel averages miss a corner extreme by c/N: r(N) = r* - c/N + O(1/N²), so 2 r(N) - r(N/2) = r*.
    const double half = compute_texel_statistics(mapping, size / 2, false).solid_angle_ratio;
    s.solid_angle_ratio_extrapolated = 2.0 * s.solid_angle_ratio - half;
  }
  return s;
}

}  // namespace specula::envmap
