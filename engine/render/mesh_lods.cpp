#include "render/mesh_lods.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>

namespace specula::render {

std::vector<SimplifiedLevel> simplify_levels(const scene::Primitive& primitive) {
  std::vector<SimplifiedLevel> levels;
  const size_t full = primitive.indices.size() / 3 * 3;
  if (full / 3 < kMinLodTriangles || primitive.positions.empty()) return levels;
  const float* positions = &primitive.positions[0].x;
  const size_t vertex_count = primitive.positions.size();
  // The simplifier's errors are relative to the mesh's extent; this turns them into metres.
  const float scale = meshopt_simplifyScale(positions, vertex_count, sizeof(glm::vec3));
  size_t previous = full / 3;
  std::vector<uint32_t> out(full);
  while (levels.size() < kMaxLodLevels && previous > 8) {
    const size_t target = std::max<size_t>(previous / 4, 1) * 3;
    float relative_error = 0.0f;
    // Target error 1 (the whole extent): the triangle target alone decides how far it goes; the
    // error it reports is what decides where the level may be drawn.
    const size_t count = meshopt_simplify(out.data(), primitive.indices.data(), full, positions, vertex_count,
                                          sizeof(glm::vec3), target, 1.0f, 0, &relative_error);
    if (count == 0 || count / 3 > previous / 2) break;  // it cannot go much further: no level pays
    levels.push_back({std::vector<uint32_t>(out.begin(), out.begin() + ptrdiff_t(count)), relative_error * scale});
    previous = count / 3;
  }
  // Each run starts from the full mesh, so errors need not come out sorted; a coarser level is
  // never more exact than a finer one, so each takes at least the error of the level before it.
  for (size_t i = 1; i < levels.size(); ++i) levels[i].error = std::max(levels[i].error, levels[i - 1].error);
  return levels;
}

float probe_texel_angle(int size) {
  const float side = 2.0f / float(std::max(size, 1));  // one texel of the face's [-1, 1] square
  return side * std::sqrt(2.0f) / 3.0f;
}

float lod_error_angle(float world_error, const frame::Aabb& bounds, const glm::vec3& eye) {
  if (world_error <= 0.0f) return 0.0f;
  const float d = glm::distance(eye, glm::clamp(eye, bounds.min, bounds.max));
  if (d <= world_error) return float(M_PI / 2);
  return std::asin(world_error / d);
}

float max_scale(const glm::mat4& world) {
  // The largest eigenvalue of the symmetric A = M^T M (closed form for 3x3), its square root.
  const glm::dmat3 m{glm::mat3(world)};
  const glm::dmat3 a = glm::transpose(m) * m;
  const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
  const double p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) + (a[2][2] - q) * (a[2][2] - q) + 2.0 * off;
  if (p2 <= 1e-30 * (q * q + 1e-30)) return float(std::sqrt(std::max(q, 0.0)));
  const double p = std::sqrt(p2 / 6.0);
  const glm::dmat3 b = (a - q * glm::dmat3(1.0)) / p;
  const double phi = std::acos(std::clamp(glm::determinant(b) / 2.0, -1.0, 1.0)) / 3.0;
  return float(std::sqrt(std::max(q + 2.0 * p * std::cos(phi), 0.0)));
}

int choose_lod(const std::vector<MeshLod>& lods, float scale, const frame::Aabb& bounds, const glm::vec3& eye,
               float texel_angle) {
  for (int i = int(lods.size()) - 1; i >= 0; --i)
    if (lod_error_angle(lods[size_t(i)].error * scale, bounds, eye) <= texel_angle) return i;
  return -1;
}

}  // namespace specula::render
