#pragma once
// A small builder over tinygltf::Model for generated assets: triangle meshes with positions,
// normals, uvs and optional vertex colours, metallic-roughness materials with one optional texture
// and emission, KHR_lights_punctual lights, nodes; written as .gltf with a .bin beside it.
#include <tiny_gltf.h>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace specula::tools {

struct MeshData {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<glm::vec4> colors;  // COLOR_0, linear RGBA; empty: none (quads and boxes leave it empty)
  std::vector<uint32_t> indices;

  // A planar quad at `corner` spanned by `u` and `v`, facing cross(u, v); uvs run 0..uv_scale.
  void add_quad(glm::vec3 corner, glm::vec3 u, glm::vec3 v, glm::vec2 uv_scale = {1, 1});
  // The same quad as `cells` x `cells` smaller quads (the same surface and uvs, more triangles:
  // for measuring what tessellation does to vertex-warped passes such as dual-paraboloid probes).
  void add_grid(glm::vec3 corner, glm::vec3 u, glm::vec3 v, int cells, glm::vec2 uv_scale = {1, 1});
};

MeshData make_box(glm::vec3 half_extent, glm::vec2 uv_scale = {1, 1});
MeshData make_sphere(float radius, int rings, int segments);

// How COLOR_0 is stored: the encodings glTF allows (floats, normalized unsigned bytes or shorts),
// RGB drops alpha.
enum class ColorEncoding { FloatRgba, Unorm8Rgb, Unorm16Rgba };

// A KHR_lights_punctual light: type "directional", "point" or "spot"; range 0: infinite; cone
// angles in radians (spot only).
struct LightSpec {
  std::string name, type;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float range = 0.0f;
  float inner_cone = 0.0f, outer_cone = 0.7853982f;
};

class GltfWriter {
 public:
  GltfWriter();
  // Returns the texture index; `uri` is relative to the .gltf file.
  int add_texture(const std::string& uri, int wrap = TINYGLTF_TEXTURE_WRAP_REPEAT);
  int add_material(const std::string& name, glm::vec4 base_color, int base_color_texture = -1, float metallic = 0.0f,
                   float roughness = 1.0f);
  // glTF alphaMode MASK with `cutoff` on a material made by add_material.
  void set_alpha_mask(int material, double cutoff);
  // emissiveFactor, emissiveTexture (-1: none) and, unless 1, KHR_materials_emissive_strength.
  void set_emission(int material, glm::vec3 factor, int texture = -1, float strength = 1.0f);
  // Geometry buffers of `mesh` (accessors shared by every glTF mesh made from it).
  int add_geometry(const MeshData& mesh, ColorEncoding colors = ColorEncoding::FloatRgba);
  int add_mesh(const std::string& name, int geometry, int material);
  int add_node(const std::string& name, int mesh, glm::vec3 translation = glm::vec3(0.0f), glm::vec3 scale = glm::vec3(1.0f));
  // A root node placing a new light (it shines down the node's -Z).
  int add_light(const LightSpec& light, glm::vec3 translation, glm::quat rotation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  // Writes `file` (.gltf) and `file` with .bin; throws std::runtime_error on failure.
  void write(const std::filesystem::path& file);

 private:
  int add_accessor(const void* data, size_t bytes, int component, int type, size_t count, int target,
                   std::vector<double> min = {}, std::vector<double> max = {});
  struct Geometry {
    int positions, normals, uvs, indices;
    int colors = -1;
  };
  tinygltf::Model model_;
  std::vector<unsigned char> bytes_;
  std::vector<Geometry> geometries_;
};

}  // namespace specula::tools
