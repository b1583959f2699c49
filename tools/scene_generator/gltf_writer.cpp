#include "gltf_writer.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace specula::tools {

void MeshData::add_quad(glm::vec3 corner, glm::vec3 u, glm::vec3 v, glm::vec2 uv_scale) {
  const uint32_t base = uint32_t(positions.size());
  const glm::vec3 n = glm::normalize(glm::cross(u, v));
  const glm::vec3 p[4] = {corner, corner + u, corner + u + v, corner + v};
  // glTF uv origin is the top-left of the image: v grows downwards, so the quad's +v edge is uv 0.
  const glm::vec2 t[4] = {{0, uv_scale.y}, {uv_scale.x, uv_scale.y}, {uv_scale.x, 0}, {0, 0}};
  for (int i = 0; i < 4; ++i) {
    positions.push_back(p[i]);
    normals.push_back(n);
    uvs.push_back(t[i]);
  }
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(base + i);
}

void MeshData::add_grid(glm::vec3 corner, glm::vec3 u, glm::vec3 v, int cells, glm::vec2 uv_scale) {
  const uint32_t base = uint32_t(positions.size());
  const glm::vec3 n = glm::normalize(glm::cross(u, v));
  const uint32_t row = uint32_t(cells) + 1;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      const float a = float(i) / float(cells), b = float(j) / float(cells);
      positions.push_back(corner + a * u + b * v);
      normals.push_back(n);
      uvs.push_back({a * uv_scale.x, (1.0f - b) * uv_scale.y});  // as add_quad: the +v edge is uv 0
    }
  for (uint32_t j = 0; j < uint32_t(cells); ++j)
    for (uint32_t i = 0; i < uint32_t(cells); ++i) {
      const uint32_t q = base + j * row + i;
      for (uint32_t k : {q, q + 1, q + row + 1, q, q + row + 1, q + row}) indices.push_back(k);
    }
}

MeshData make_box(glm::vec3 h, glm::vec2 uv) {
  MeshData m;
  const glm::vec3 x{2 * h.x, 0, 0}, y{0, 2 * h.y, 0}, z{0, 0, 2 * h.z};
  m.add_quad({-h.x, -h.y, h.z}, x, y, uv);      // +z
  m.add_quad({h.x, -h.y, -h.z}, -x, y, uv);     // -z
  m.add_quad({h.x, -h.y, h.z}, -z, y, uv);      // +x
  m.add_quad({-h.x, -h.y, -h.z}, z, y, uv);     // -x
  m.add_quad({-h.x, h.y, h.z}, x, -z, uv);      // +y
  m.add_quad({-h.x, -h.y, -h.z}, x, z, uv);     // -y
  return m;
}

MeshData make_sphere(float radius, int rings, int segments) {
  MeshData m;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const float theta = glm::pi<float>() * float(r) / float(rings);
      const float phi = 2.0f * glm::pi<float>() * float(s) / float(segments);
      const glm::vec3 n{std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
      m.positions.push_back(radius * n);
      m.normals.push_back(n);
      m.uvs.push_back({float(s) / float(segments), float(r) / float(rings)});
    }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(r * (segments + 1) + s), b = a + uint32_t(segments + 1);
      for (uint32_t i : {a, b, a + 1, a + 1, b, b + 1}) m.indices.push_back(i);
    }
  return m;
}

GltfWriter::GltfWriter() {
  model_.asset.version = "2.0";
  model_.asset.generator = "specula scene_generator";
  model_.scenes.emplace_back();
  model_.defaultScene = 0;
}

int GltfWriter::add_accessor(const void* data, size_t bytes, int component, int type, size_t count, int target,
                             std::vector<double> min, std::vector<double> max) {
  while (bytes_.size() % 4) bytes_.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = bytes_.size();
  view.byteLength = bytes;
  view.target = target;
  bytes_.insert(bytes_.end(), static_cast<const unsigned char*>(data), static_cast<const unsigned char*>(data) + bytes);
  model_.bufferViews.push_back(view);
  tinygltf::Accessor a;
  a.bufferView = int(model_.bufferViews.size() - 1);
  a.componentType = component;
  a.type = type;
  a.count = count;
  a.minValues = std::move(min);
  a.maxValues = std::move(max);
  model_.accessors.push_back(a);
  return int(model_.accessors.size() - 1);
}

int GltfWriter::add_geometry(const MeshData& m, ColorEncoding encoding) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  Geometry g;
  g.positions = add_accessor(m.positions.data(), m.positions.size() * 12, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                             m.positions.size(), TINYGLTF_TARGET_ARRAY_BUFFER, {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z});
  g.normals = add_accessor(m.normals.data(), m.normals.size() * 12, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                           m.normals.size(), TINYGLTF_TARGET_ARRAY_BUFFER);
  g.uvs = add_accessor(m.uvs.data(), m.uvs.size() * 8, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, m.uvs.size(),
                       TINYGLTF_TARGET_ARRAY_BUFFER);
  g.indices = add_accessor(m.indices.data(), m.indices.size() * 4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                           TINYGLTF_TYPE_SCALAR, m.indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  if (!m.colors.empty()) {
    const size_t n = m.colors.size();
    if (encoding == ColorEncoding::FloatRgba) {
      g.colors = add_accessor(m.colors.data(), n * 16, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n, TINYGLTF_TARGET_ARRAY_BUFFER);
    } else if (encoding == ColorEncoding::Unorm8Rgb) {
      std::vector<uint8_t> packed;  // 3 bytes per colour, each element padded to 4 (glTF vertex alignment)
      for (const glm::vec4& c : m.colors)
        packed.insert(packed.end(), {uint8_t(std::lround(c.r * 255.0f)), uint8_t(std::lround(c.g * 255.0f)),
                                     uint8_t(std::lround(c.b * 255.0f)), 0});
      g.colors = add_accessor(packed.data(), packed.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC3, n,
                              TINYGLTF_TARGET_ARRAY_BUFFER);
      model_.bufferViews.back().byteStride = 4;
    } else {
      std::vector<uint16_t> packed;
      for (const glm::vec4& c : m.colors)
        for (int k = 0; k < 4; ++k) packed.push_back(uint16_t(std::lround(c[k] * 65535.0f)));
      g.colors = add_accessor(packed.data(), packed.size() * 2, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4, n,
                              TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    if (encoding != ColorEncoding::FloatRgba) model_.accessors.back().normalized = true;
  }
  geometries_.push_back(g);
  return int(geometries_.size() - 1);
}

int GltfWriter::add_texture(const std::string& uri, int wrap) {
  tinygltf::Image image;
  image.uri = uri;
  image.name = uri;
  model_.images.push_back(image);
  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  sampler.wrapS = wrap;
  sampler.wrapT = wrap;
  model_.samplers.push_back(sampler);
  tinygltf::Texture texture;
  texture.source = int(model_.images.size() - 1);
  texture.sampler = int(model_.samplers.size() - 1);
  model_.textures.push_back(texture);
  return int(model_.textures.size() - 1);
}

int GltfWriter::add_material(const std::string& name, glm::vec4 c, int texture, float metallic, float roughness) {
  tinygltf::Material m;
  m.name = name;
  m.pbrMetallicRoughness.baseColorFactor = {c.r, c.g, c.b, c.a};
  m.pbrMetallicRoughness.baseColorTexture.index = texture;
  m.pbrMetallicRoughness.metallicFactor = metallic;
  m.pbrMetallicRoughness.roughnessFactor = roughness;
  model_.materials.push_back(m);
  return int(model_.materials.size() - 1);
}

void GltfWriter::set_alpha_mask(int material, double cutoff) {
  tinygltf::Material& m = model_.materials.at(size_t(material));
  m.alphaMode = "MASK";
  m.alphaCutoff = cutoff;
}

void GltfWriter::set_emission(int material, glm::vec3 factor, int texture, float strength) {
  tinygltf::Material& m = model_.materials.at(size_t(material));
  m.emissiveFactor = {factor.r, factor.g, factor.b};
  m.emissiveTexture.index = texture;
  if (strength == 1.0f) return;
  m.extensions["KHR_materials_emissive_strength"] = tinygltf::Value(tinygltf::Value::Object{{"emissiveStrength", tinygltf::Value(double(strength))}});
  const std::string used = "KHR_materials_emissive_strength";
  if (std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), used) == model_.extensionsUsed.end())
    model_.extensionsUsed.push_back(used);
}

int GltfWriter::add_light(const LightSpec& spec, glm::vec3 t, glm::quat r) {
  tinygltf::Light light;
  light.name = spec.name;
  light.type = spec.type;
  light.color = {spec.color.r, spec.color.g, spec.color.b};
  light.intensity = spec.intensity;
  light.range = spec.range;
  light.spot.innerConeAngle = spec.inner_cone;
  light.spot.outerConeAngle = spec.outer_cone;
  model_.lights.push_back(light);
  tinygltf::Node n;
  n.name = spec.name;
  n.translation = {t.x, t.y, t.z};
  if (r != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) n.rotation = {r.x, r.y, r.z, r.w};
  n.extensions["KHR_lights_punctual"] = tinygltf::Value(tinygltf::Value::Object{{"light", tinygltf::Value(int(model_.lights.size() - 1))}});
  model_.nodes.push_back(n);
  const int index = int(model_.nodes.size() - 1);
  model_.scenes[0].nodes.push_back(index);
  return index;
}

int GltfWriter::add_mesh(const std::string& name, int geometry, int material) {
  const Geometry& g = geometries_[size_t(geometry)];
  tinygltf::Primitive p;
  p.attributes = {{"POSITION", g.positions}, {"NORMAL", g.normals}, {"TEXCOORD_0", g.uvs}};
  if (g.colors >= 0) p.attributes["COLOR_0"] = g.colors;
  p.indices = g.indices;
  p.material = material;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(p);
  model_.meshes.push_back(mesh);
  return int(model_.meshes.size() - 1);
}

int GltfWriter::add_node(const std::string& name, int mesh, glm::vec3 t, glm::vec3 s) {
  tinygltf::Node n;
  n.name = name;
  n.mesh = mesh;
  if (t != glm::vec3(0.0f)) n.translation = {t.x, t.y, t.z};
  if (s != glm::vec3(1.0f)) n.scale = {s.x, s.y, s.z};
  model_.nodes.push_back(n);
  const int index = int(model_.nodes.size() - 1);
  model_.scenes[0].nodes.push_back(index);
  return index;
}

void GltfWriter::write(const std::filesystem::path& file) {
  std::filesystem::path bin = file;
  bin.replace_extension(".bin");
  tinygltf::Buffer buffer;
  buffer.data = bytes_;
  buffer.uri = bin.filename().string();
  model_.buffers = {buffer};
  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToFile(&model_, file.string(), false, false, true, false))
    throw std::runtime_error("could not write " + file.string());
}

}  // namespace specula::tools
