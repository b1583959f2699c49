#pragma once
// A small builder over tinygltf::Model for generated assets: triangle meshes with positions,
// normals and uvs, metallic-roughness materials, one optional texture, nodes; written as .gltf
// with a .bin beside it.
#include <tiny_gltf.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace specula::tools {

struct MeshData {
  std::vector<glm::vec3> positions, normals;
  std::vector<glm::vec2> uvs;
  std::vector<uint32_t> indices;

  // A planar quad at `corner` spanned by `u` and `v`, facing cross(u, v); uvs run 0..uv_scale.
  void add_quad(glm::vec3 corner, glm::vec3 u, glm::vec3 v, glm::vec2 uv_scale = {1, 1});
  // The same quad as `cells` x `cells` smaller quads (the same surface and uvs, more triangles:
  // for measuring what tessellation does to vertex-warped passes such as dual-paraboloid probes).
  void add_grid(glm::vec3 corner, glm::vec3 u, glm::vec3 v, int cells, glm::vec2 uv_scale = {1, 1});
};

MeshData make_box(glm::vec3 half_extent, glm::vec2 uv_scale = {1, 1});
MeshData make_sphere(float radius, int rings, int segments);

class GltfWriter {
 public:
  GltfWriter();
  // Returns the texture index; `uri` is relative to the .gltf file.
  int add_texture(const std::string& uri, int wrap = TINYGLTF_TEXTURE_WRAP_REPEAT);
  int add_material(const std::string& name, glm::vec4 base_color, int base_color_texture = -1, float metallic = 0.0f,
                   float roughness = 1.0f);
  // glTF alphaMode MASK with `cutoff` on a material made by add_material.
  void set_alpha_mask(int material, double cutoff);
  // Geometry buffers of `mesh` (accessors shared by every glTF mesh made from it).
  int add_geometry(const MeshData& mesh);
  int add_mesh(const std::string& name, int geometry, int material);
  int add_node(const std::string& name, int mesh, glm::vec3 translation = glm::vec3(0.0f), glm::vec3 scale = glm::vec3(1.0f));
  // Writes `file` (.gltf) and `file` with .bin; throws std::runtime_error on failure.
  void write(const std::filesystem::path& file);

 private:
  int add_accessor(const void* data, size_t bytes, int component, int type, size_t count, int target,
                   std::vector<double> min = {}, std::vector<double> max = {});
  struct Geometry {
    int positions, normals, uvs, indices;
  };
  tinygltf::Model model_;
  std::vector<unsigned char> bytes_;
  std::vector<Geometry> geometries_;
};

}  // namespace specula::tools
