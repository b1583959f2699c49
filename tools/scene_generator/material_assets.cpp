#include "material_assets.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

#include "core/image.h"
#include "gltf_writer.h"

namespace specula::tools {
namespace {

// Vertical bands of three colours with a horizontal ramp in brightness: flat areas and edges.
void write_glow(const std::filesystem::path& file) {
  constexpr int kWidth = 64, kHeight = 32;
  const glm::vec3 bands[3] = {{1.0f, 0.35f, 0.1f}, {0.2f, 0.9f, 0.5f}, {0.3f, 0.45f, 1.0f}};
  Image image(kWidth, kHeight, 4);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const glm::vec3 c = bands[(x / 8) % 3] * (0.25f + 0.75f * float(y) / float(kHeight - 1));
      float* p = image.at(x, y);
      p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1.0f;
    }
  save_image(file, image, Encoding::Srgb);
}

void write_emissive(const std::filesystem::path& file) {
  GltfWriter w;
  const int glow = w.add_texture("glow.png");
  const int cube = w.add_geometry(make_box(glm::vec3(0.25f)));
  const float strengths[3] = {1.0f, 2.0f, 4.0f};
  for (int i = 0; i < 3; ++i) {
    const std::string name = "emissive cube " + std::to_string(i);
    const int material = w.add_material(name, {0.5f, 0.5f, 0.5f, 1.0f});
    w.set_emission(material, {0.2f, 0.5f, 1.0f}, -1, strengths[i]);
    w.add_node(name, w.add_mesh(name, cube, material), {0.9f * float(i - 1), 0.45f, 0.0f});
  }
  MeshData backdrop;
  backdrop.add_quad({-1.8f, 0.2f, -1.0f}, {3.6f, 0, 0}, {0, 1.6f, 0}, {2.0f, 1.0f});
  const int glowing = w.add_material("glow backdrop", {0.5f, 0.5f, 0.5f, 1.0f});
  w.set_emission(glowing, {1.0f, 0.8f, 0.6f}, glow, 1.5f);
  w.add_node("backdrop", w.add_mesh("backdrop", w.add_geometry(backdrop), glowing));
  MeshData floor;
  floor.add_quad({-2.0f, 0.0f, 2.0f}, {4, 0, 0}, {0, 0, -4});
  w.add_node("floor", w.add_mesh("floor", w.add_geometry(floor), w.add_material("floor", {0.8f, 0.8f, 0.8f, 1.0f})));
  w.write(file);
}

// The shortest rotation taking the node's -Z (where glTF lights shine) to `direction` (not +Z):
// the half-way quaternion (1 + a.b, a x b), normalised.
glm::quat aim(glm::vec3 direction) {
  const glm::vec3 a(0, 0, -1), b = glm::normalize(direction), c = glm::cross(a, b);
  return glm::normalize(glm::quat(1.0f + glm::dot(a, b), c.x, c.y, c.z));
}

void write_lamps(const std::filesystem::path& file) {
  GltfWriter w;
  MeshData floor;
  floor.add_grid({-3.0f, 0.0f, 3.0f}, {6, 0, 0}, {0, 0, -6}, 12);
  for (const glm::vec3& p : floor.positions)
    floor.colors.push_back({0.55f + 0.3f * std::sin(p.x * 0.9f), 0.6f, 0.55f + 0.3f * std::cos(p.z * 0.7f), 1.0f});
  w.add_node("floor", w.add_mesh("floor", w.add_geometry(floor), w.add_material("floor", {1, 1, 1, 1})));

  MeshData rgb_box = make_box(glm::vec3(0.4f));  // corner colours of the RGB cube
  for (const glm::vec3& p : rgb_box.positions) rgb_box.colors.push_back({p / 0.8f + 0.5f, 1.0f});
  w.add_node("unorm8 box", w.add_mesh("unorm8 box", w.add_geometry(rgb_box, ColorEncoding::Unorm8Rgb), w.add_material("unorm8 box", {1, 1, 1, 1})),
             {-1.3f, 0.4f, 0.0f});
  MeshData face_box = make_box(glm::vec3(0.4f));  // each face its own tint
  for (const glm::vec3& n : face_box.normals) face_box.colors.push_back({0.3f + 0.7f * glm::abs(n), 1.0f});
  w.add_node("unorm16 box",
             w.add_mesh("unorm16 box", w.add_geometry(face_box, ColorEncoding::Unorm16Rgba), w.add_material("unorm16 box", {0.9f, 0.9f, 0.9f, 1})),
             {0.0f, 0.4f, -0.7f});
  MeshData sphere = make_sphere(0.45f, 24, 36);
  for (const glm::vec3& p : sphere.positions) {
    const float t = p.y / 0.9f + 0.5f;  // latitude, 0 at the bottom
    sphere.colors.push_back({1.0f - 0.6f * t, 0.5f + 0.4f * t, 0.4f + 0.6f * t, 1.0f});
  }
  const int checker = w.add_texture("checker.png");
  w.add_node("textured sphere", w.add_mesh("textured sphere", w.add_geometry(sphere), w.add_material("textured sphere", {1, 1, 1, 1}, checker)),
             {1.3f, 0.45f, 0.2f});

  w.add_light({.name = "moon", .type = "directional", .color = {0.6f, 0.7f, 1.0f}, .intensity = 0.4f}, {0, 5, 0},
              aim({0.3f, -1.0f, -0.4f}));
  w.add_light({.name = "bulb", .type = "point", .color = {1.0f, 0.85f, 0.6f}, .intensity = 5.0f, .range = 5.0f}, {-0.6f, 1.6f, 1.2f});
  const glm::vec3 spot_at{1.6f, 3.2f, 1.5f};
  w.add_light({.name = "spot", .type = "spot", .intensity = 30.0f, .range = 12.0f, .inner_cone = glm::radians(12.0f),
               .outer_cone = glm::radians(25.0f)},
              spot_at, aim(glm::vec3(1.3f, 0.45f, 0.2f) - spot_at));
  w.write(file);
}

}  // namespace

void write_material_assets(const std::filesystem::path& assets_dir) {
  write_glow(assets_dir / "glow.png");
  write_emissive(assets_dir / "emissive.gltf");
  write_lamps(assets_dir / "lamps.gltf");
}

}  // namespace specula::tools
