#include "frame/procedural_mesh.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace specula::frame {

MeshData make_cube() {
  MeshData m;
  // For each face: its normal and the two axes spanning it, chosen so that u x v = normal
  // (which makes the index order below counter-clockwise from outside).
  struct Face {
    glm::vec3 n, u, v;
  };
  const Face faces[6] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                         {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                         {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
  for (const Face& f : faces) {
    const uint32_t base = uint32_t(m.vertices.size());
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const glm::vec2& c : corners) {
      const glm::vec3 p = f.n + (c.x * 2 - 1) * f.u + (c.y * 2 - 1) * f.v;
      m.vertices.push_back({p, f.n, {c.x, 1 - c.y}});
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return m;
}

MeshData make_uv_sphere(uint32_t rings, uint32_t segments) {
  assert(rings >= 3 && segments >= 3);
  MeshData m;
  for (uint32_t r = 0; r <= rings; ++r) {
    const float theta = std::numbers::pi_v<float> * float(r) / float(rings);  // from +y down
    for (uint32_t s = 0; s <= segments; ++s) {
      const float phi = 2 * std::numbers::pi_v<float> * float(s) / float(segments);
      const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
      m.vertices.push_back({n, n, {float(s) / float(segments), float(r) / float(rings)}});
    }
  }
  const uint32_t row = segments + 1;
  for (uint32_t r = 0; r < rings; ++r)
    for (uint32_t s = 0; s < segments; ++s) {
      const uint32_t a = r * row + s, b = a + row;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  return m;
}

scene::Primitive to_primitive(const MeshData& mesh) {
  scene::Primitive p;
  for (const MeshVertex& v : mesh.vertices) {
    p.positions.push_back(v.position);
    p.normals.push_back(v.normal);
    p.uv0.push_back(v.uv);
  }
  p.indices = mesh.indices;
  return p;
}

}  // namespace specula::frame
