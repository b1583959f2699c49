// scene_generator OUT_DIR: writes the glTF assets of the bundled scenes (scenes/assets), all made
// here from code so their licence is the project's:
//   checker.png    a 64x64 two-tone checker (sRGB), for textured floors and boxes
//   room.gltf      a 4 x 3 x 4 m closed room, one node per wall, walls facing inwards: red left,
//                  green right, white elsewhere, a window hole in the back (-z) wall, checker floor
//   room-fine.gltf the same room with every wall quad split 16 x 16 (dual-paraboloid tessellation)
//   sphere.gltf    a unit-radius UV sphere
//   box.gltf       a 1 m cube with the checker on every face
//   swatches.gltf  64 small boxes on an 8 x 8 grid with 16 materials in turn (many-material scene)
//   many-materials.gltf, many-materials/  1,000 objects, 100 textured materials, and the scene
//                  file that uses them, OUT_DIR/../many-materials.json (many_materials.h)
//   glow.png, emissive.gltf, lamps.gltf  emission, vertex colours and KHR_lights_punctual
//                  (material_assets.h)
#include <cstdio>
#include <exception>
#include <filesystem>

#include "core/image.h"
#include "gltf_writer.h"
#include "many_materials.h"
#include "material_assets.h"

namespace {

using specula::tools::GltfWriter;
using specula::tools::MeshData;

void write_checker(const std::filesystem::path& file) {
  constexpr int kSize = 64, kCell = 8;
  specula::Image image(kSize, kSize, 4);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const bool odd = ((x / kCell) + (y / kCell)) % 2 != 0;
      const float v = odd ? 0.8f : 0.2f;  // linear
      float* p = image.at(x, y);
      p[0] = v, p[1] = v * 0.95f, p[2] = v * 0.85f, p[3] = 1.0f;
    }
  specula::save_image(file, image, specula::Encoding::Srgb);
}

// cells: each wall quad as cells x cells quads (1: two triangles per quad).
void write_room(const std::filesystem::path& file, int cells) {
  GltfWriter w;
  const int checker = w.add_texture("checker.png");
  const int white = w.add_material("white wall", {0.75f, 0.75f, 0.75f, 1});
  const int red = w.add_material("red wall", {0.75f, 0.08f, 0.06f, 1});
  const int green = w.add_material("green wall", {0.10f, 0.60f, 0.12f, 1});
  const int floor_material = w.add_material("checker floor", {1, 1, 1, 1}, checker);
  auto wall = [&](const char* name, int material, auto build) {
    MeshData m;
    build(m);
    w.add_node(name, w.add_mesh(name, w.add_geometry(m), material));
  };
  auto quad = [cells](MeshData& m, glm::vec3 corner, glm::vec3 u, glm::vec3 v, glm::vec2 uv = {1, 1}) {
    if (cells == 1)
      m.add_quad(corner, u, v, uv);
    else
      m.add_grid(corner, u, v, cells, uv);
  };
  wall("floor", floor_material, [&](MeshData& m) { quad(m, {-2, 0, 2}, {4, 0, 0}, {0, 0, -4}, {4, 4}); });
  wall("ceiling", white, [&](MeshData& m) { quad(m, {-2, 3, -2}, {4, 0, 0}, {0, 0, 4}); });
  wall("left_wall", red, [&](MeshData& m) { quad(m, {-2, 0, -2}, {0, 3, 0}, {0, 0, 4}); });
  wall("right_wall", green, [&](MeshData& m) { quad(m, {2, 0, -2}, {0, 0, 4}, {0, 3, 0}); });
  wall("front_wall", white, [&](MeshData& m) { quad(m, {2, 0, 2}, {-4, 0, 0}, {0, 3, 0}); });
  // The back wall around a window x in [-0.8, 0.8], y in [1.0, 2.2].
  wall("back_wall", white, [&](MeshData& m) {
    quad(m, {-2, 0, -2}, {4, 0, 0}, {0, 1, 0});
    quad(m, {-2, 2.2f, -2}, {4, 0, 0}, {0, 0.8f, 0});
    quad(m, {-2, 1, -2}, {1.2f, 0, 0}, {0, 1.2f, 0});
    quad(m, {0.8f, 1, -2}, {1.2f, 0, 0}, {0, 1.2f, 0});
  });
  w.write(file);
}

void write_single(const std::filesystem::path& file, const char* name, const MeshData& mesh, glm::vec4 colour, int texture_uri) {
  GltfWriter w;
  const int texture = texture_uri ? w.add_texture("checker.png") : -1;
  w.add_node(name, w.add_mesh(name, w.add_geometry(mesh), w.add_material(name, colour, texture)));
  w.write(file);
}

void write_swatches(const std::filesystem::path& file) {
  GltfWriter w;
  constexpr int kMaterials = 16, kGrid = 8;
  const int geometry = w.add_geometry(specula::tools::make_box(glm::vec3(0.2f)));
  int meshes[kMaterials];
  for (int i = 0; i < kMaterials; ++i) {
    // Hues around the colour wheel, two brightness levels.
    const float h = float(i % 8) / 8.0f, k = i < 8 ? 0.8f : 0.4f;
    const glm::vec3 c = k * glm::clamp(glm::abs(glm::mod(h * 6.0f + glm::vec3(0, 4, 2), 6.0f) - 3.0f) - 1.0f, 0.0f, 1.0f);
    const int material = w.add_material("swatch " + std::to_string(i), glm::vec4(c + 0.05f, 1.0f));
    meshes[i] = w.add_mesh("swatch " + std::to_string(i), geometry, material);
  }
  for (int y = 0; y < kGrid; ++y)
    for (int x = 0; x < kGrid; ++x) {
      const int i = y * kGrid + x;
      w.add_node("swatch node " + std::to_string(i), meshes[(i * 5) % kMaterials],
                 {0.6f * (float(x) - 3.5f), 0.2f, 0.6f * (float(y) - 3.5f)});
    }
  w.write(file);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: scene_generator OUT_DIR\n");
    return 2;
  }
  try {
    std::filesystem::path out = argv[1];
    if (!out.has_filename()) out = out.parent_path();  // "scenes/assets/" names the folder too
    std::filesystem::create_directories(out);
    write_checker(out / "checker.png");
    write_room(out / "room.gltf", 1);
    write_room(out / "room-fine.gltf", 16);
    write_single(out / "sphere.gltf", "sphere", specula::tools::make_sphere(1.0f, 32, 48), {0.9f, 0.9f, 0.9f, 1}, 0);
    write_single(out / "box.gltf", "box", specula::tools::make_box(glm::vec3(0.5f)), {1, 1, 1, 1}, 1);
    write_swatches(out / "swatches.gltf");
    specula::tools::write_many_materials(out, out.parent_path() / "many-materials.json");
    specula::tools::write_material_assets(out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
