#include "many_materials.h"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "core/image.h"
#include "gltf_writer.h"

namespace specula::tools {
namespace {

constexpr int kTextures = 100;
constexpr int kColumns = 40, kRows = 25;  // 1,000 objects
constexpr float kSpacing = 0.7f;

glm::vec3 hue(float h) {
  return glm::clamp(glm::abs(glm::mod(h * 6.0f + glm::vec3(0, 4, 2), 6.0f) - 3.0f) - 1.0f, 0.0f, 1.0f);
}

// Texture i: its size, pattern and colours follow from i alone, so the assets are reproducible.
struct TextureSpec {
  int width, height;
  int wrap;           // glTF wrap mode
  bool masked;        // alpha 0 in the pattern's holes (alphaMode MASK)
  float uv_scale;     // 2 for repeating textures: the pattern shows twice across a face
};

TextureSpec texture_spec(int i) {
  static constexpr int kSizes[] = {16, 24, 32, 48, 64, 96, 128, 160, 192, 256};
  TextureSpec t{kSizes[(i * 7) % 10], kSizes[(i * 3 + 1) % 10], TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE, i % 10 == 3, 1.0f};
  if (i % 3 == 0) t.wrap = TINYGLTF_TEXTURE_WRAP_REPEAT, t.uv_scale = 2.0f;
  else if (i % 7 == 0) t.wrap = TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT, t.uv_scale = 2.0f;
  return t;
}

void write_texture(const std::filesystem::path& file, int i, const TextureSpec& spec) {
  Image image(spec.width, spec.height, 4);
  const glm::vec3 a = 0.15f + 0.7f * hue(float(i) / kTextures), b = 0.9f - 0.6f * hue(float(i * 37 % kTextures) / kTextures);
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      const float u = (float(x) + 0.5f) / float(spec.width), v = (float(y) + 0.5f) / float(spec.height);
      float t = 0.0f;
      switch (i % 4) {
        case 0: t = float((int(u * 4) + int(v * 4)) % 2); break;                          // checker
        case 1: t = 0.5f + 0.5f * std::sin(6.2831853f * 3.0f * (u + 0.5f * v)); break;  // stripes
        case 2: t = float(int(std::hypot(u - 0.5f, v - 0.5f) * 10.0f) % 2); break;      // rings
        default: t = std::hypot(std::fmod(u * 3, 1.0f) - 0.5f, std::fmod(v * 3, 1.0f) - 0.5f) < 0.3f; break;  // dots
      }
      const glm::vec3 c = glm::mix(a, b, t);
      float* p = image.at(x, y);
      p[0] = c.r, p[1] = c.g, p[2] = c.b;
      p[3] = spec.masked && t < 0.5f ? 0.0f : 1.0f;
    }
  save_image(file, image, Encoding::Srgb);
}

std::string scene_json(const std::string& gltf_uri) {
  std::string entities;
  auto add = [&](const std::string& e) { entities += (entities.empty() ? "    " : ",\n    ") + e; };
  add(R"({"name": "sky", "environment": {"image": "courtyard", "mapping": "equirect", "intensity": 1.0}})");
  add(R"({"name": "sun", "transform": {"rotation": [-0.3826834, 0.1, 0, 0.9184]}, "light": {"type": "directional", "intensity": 3}})");
  add(R"({"name": "camera", "transform": {"translation": [0, 7.5, 13], "rotation": [-0.2588190, 0, 0, 0.9659258]}, )"
      R"("camera": {"fov_y_degrees": 60, "near": 0.1, "far": 60}})");
  add(R"({"name": "floor", "transform": {"translation": [0, -0.05, 0], "scale": [30, 0.1, 19]}, "mesh": {"asset": "box"}})");
  add(R"({"name": "objects", "mesh": {"asset": "objects"}})");
  add(R"({"name": "field_probe", "transform": {"translation": [0, 1.6, 2]}, )"
      R"("probe": {"mapping": "cube", "size": 64, "near": 0.05, "far": 30, "update": "every_frame"}})");
  for (int m = 0; m < 3; ++m)
    add(fmt::format(R"({{"name": "mirror_{}", "transform": {{"translation": [{}, 1.6, 2], "scale": 0.6}}, "mesh": {{"asset": "sphere"}}, )"
                    R"("material_override": {{"base_color": [0.9, 0.9, 0.9, 1], "roughness": 0, "reflective": {{"reflectivity": 0.9, "probe": "field_probe"}}}}}})",
                    m + 1, 2.0f * float(m - 1)));
  return "{\n  \"version\": 1,\n  \"assets\": {\n    \"gltf\": {\"objects\": \"" + gltf_uri +
         "\", \"box\": \"assets/box.gltf\", \"sphere\": \"assets/sphere.gltf\"},\n"
         "    \"images\": {\"courtyard\": \"/usr/share/blender/datafiles/studiolights/world/courtyard.exr\"}\n  },\n"
         "  \"settings\": {\"ambient\": [0.11, 0.11, 0.11], \"camera\": \"camera\"},\n  \"entities\": [\n" +
         entities + "\n  ]\n}\n";
}

}  // namespace

void write_many_materials(const std::filesystem::path& assets_dir, const std::filesystem::path& scene_file) {
  std::filesystem::create_directories(assets_dir / "many-materials");
  GltfWriter w;
  const int box = w.add_geometry(make_box(glm::vec3(0.25f)));
  const int box_twice = w.add_geometry(make_box(glm::vec3(0.25f), {2, 2}));
  const int sphere = w.add_geometry(make_sphere(0.28f, 10, 16));
  const int panel = w.add_geometry(make_box(glm::vec3(0.3f, 0.3f, 0.05f)));
  int meshes[kTextures];
  for (int i = 0; i < kTextures; ++i) {
    const TextureSpec spec = texture_spec(i);
    const std::string uri = fmt::format("many-materials/texture_{:03d}.png", i);
    write_texture(assets_dir / uri, i, spec);
    const int material = w.add_material(fmt::format("material {:03d}", i), {1, 1, 1, 1}, w.add_texture(uri, spec.wrap));
    if (spec.masked) w.set_alpha_mask(material, 0.5);
    const int geometry = spec.uv_scale > 1.0f ? box_twice : (i % 3 == 1 ? sphere : i % 3 == 2 && !spec.masked ? panel : box);
    meshes[i] = w.add_mesh(fmt::format("object {:03d}", i), geometry, material);
  }
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kColumns; ++c) {
      const int n = r * kColumns + c;
      const float x = kSpacing * (float(c) - 0.5f * float(kColumns - 1)), z = kSpacing * (float(r) - 0.5f * float(kRows - 1));
      w.add_node(fmt::format("node {:04d}", n), meshes[(n * 37) % kTextures], {x, 0.3f, z});
    }
  w.write(assets_dir / "many-materials.gltf");
  const std::filesystem::path relative = std::filesystem::relative(assets_dir / "many-materials.gltf", scene_file.parent_path());
  std::ofstream out(scene_file);
  out << scene_json(relative.generic_string());
  if (!out) throw std::runtime_error("cannot write " + scene_file.string());
}

}  // namespace specula::tools
