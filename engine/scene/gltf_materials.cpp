// Materials, textures and samplers. Types were checked on the JSON (gltf_json_check.cpp), so the
// tinygltf values read here are known to be well-formed.
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "scene/gltf_convert.h"
#include "scene/gltf_layout.h"

namespace specula::scene {

glm::mat3 TextureTransform::matrix() const {
  // KHR_texture_transform README: T * R * S, where R's rows are (cos, sin) and (-sin, cos); glm
  // takes columns, hence the transposed-looking arguments.
  const float c = std::cos(rotation), s = std::sin(rotation);
  const glm::mat3 translation(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  const glm::mat3 rotation_matrix(c, -s, 0, s, c, 0, 0, 0, 1);
  const glm::mat3 scale_matrix(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  return translation * rotation_matrix * scale_matrix;
}

namespace detail {
namespace {

double number_or(const tinygltf::Value& object, const char* key, double fallback) {
  if (!object.IsObject() || !object.Has(key)) return fallback;
  const auto& value = object.Get(key);
  return value.IsNumber() || value.IsInt() ? value.GetNumberAsDouble() : fallback;
}

glm::vec2 vec2_or(const tinygltf::Value& object, const char* key, glm::vec2 fallback) {
  if (!object.IsObject() || !object.Has(key)) return fallback;
  const auto& value = object.Get(key);
  if (!value.IsArray() || value.ArrayLen() != 2) return fallback;
  return {float(value.Get(0).GetNumberAsDouble()), float(value.Get(1).GetNumberAsDouble())};
}

TextureRef texture_ref(int index, int tex_coord, const tinygltf::ExtensionMap& extensions) {
  TextureRef ref;
  ref.texture = index >= 0 ? index : kNoTexture;
  ref.tex_coord = tex_coord;
  if (auto it = extensions.find("KHR_texture_transform"); it != extensions.end()) {
    const auto& t = it->second;
    ref.transform.offset = vec2_or(t, "offset", {0.0f, 0.0f});
    ref.transform.rotation = float(number_or(t, "rotation", 0.0));
    ref.transform.scale = vec2_or(t, "scale", {1.0f, 1.0f});
    if (t.Has("texCoord")) {
      ref.transform.tex_coord_override = int(number_or(t, "texCoord", tex_coord));
      ref.tex_coord = ref.transform.tex_coord_override;
    }
  }
  return ref;
}

template <class Info>
TextureRef texture_ref(const Info& info) {
  return texture_ref(info.index, info.texCoord, info.extensions);
}

Wrap wrap_of(int value) {
  switch (value) {
    case int(kClampToEdge): return Wrap::ClampToEdge;
    case int(kMirroredRepeat): return Wrap::MirroredRepeat;
    default: return Wrap::Repeat;
  }
}

Sampler sampler_of(const tinygltf::Sampler& s) {
  Sampler out;
  out.wrap_u = wrap_of(s.wrapS);
  out.wrap_v = wrap_of(s.wrapT);
  out.mag_filter = s.magFilter == int(kNearest) ? Filter::Nearest : Filter::Linear;
  switch (s.minFilter) {
    case int(kNearest): out.min_filter = Filter::Nearest; out.use_mipmaps = false; break;
    case int(kLinear): out.min_filter = Filter::Linear; out.use_mipmaps = false; break;
    case int(kNearestMipmapNearest): out.min_filter = Filter::Nearest; out.mip_filter = Filter::Nearest; break;
    case int(kLinearMipmapNearest): out.min_filter = Filter::Linear; out.mip_filter = Filter::Nearest; break;
    case int(kNearestMipmapLinear): out.min_filter = Filter::Nearest; out.mip_filter = Filter::Linear; break;
    default: break;  // LINEAR_MIPMAP_LINEAR or undefined: trilinear
  }
  return out;
}

}  // namespace

std::vector<Material> convert_materials(const ConvertContext& context) {
  std::vector<Material> materials;
  for (const auto& m : context.model.materials) {
    Material out;
    out.name = m.name;
    const auto& pbr = m.pbrMetallicRoughness;
    for (int k = 0; k < 4 && k < int(pbr.baseColorFactor.size()); ++k) out.base_color_factor[k] = float(pbr.baseColorFactor[std::size_t(k)]);
    out.base_color_texture = texture_ref(pbr.baseColorTexture);
    out.metallic_factor = float(pbr.metallicFactor);
    out.roughness_factor = float(pbr.roughnessFactor);
    out.metallic_roughness_texture = texture_ref(pbr.metallicRoughnessTexture);
    out.normal_texture = texture_ref(m.normalTexture);
    out.normal_scale = float(m.normalTexture.scale);
    out.occlusion_texture = texture_ref(m.occlusionTexture);
    out.occlusion_strength = float(m.occlusionTexture.strength);
    out.emissive_texture = texture_ref(m.emissiveTexture);
    if (auto it = m.extensions.find("KHR_materials_emissive_strength"); it != m.extensions.end())
      out.emissive_strength = float(number_or(it->second, "emissiveStrength", 1.0));
    for (int k = 0; k < 3 && k < int(m.emissiveFactor.size()); ++k)
      out.emissive_factor[k] = float(m.emissiveFactor[std::size_t(k)]) * out.emissive_strength;
    out.alpha_mode = m.alphaMode == "MASK" ? AlphaMode::Mask : m.alphaMode == "BLEND" ? AlphaMode::Blend : AlphaMode::Opaque;
    out.alpha_cutoff = float(m.alphaCutoff);
    out.double_sided = m.doubleSided;
    materials.push_back(std::move(out));
  }
  return materials;
}

std::vector<Texture> convert_textures(const ConvertContext& context) {
  std::vector<Texture> textures;
  for (const auto& t : context.model.textures) {
    Texture out;
    out.image = t.source;
    if (t.sampler >= 0) out.sampler = sampler_of(context.model.samplers[std::size_t(t.sampler)]);
    textures.push_back(out);
  }
  return textures;
}

}  // namespace detail
}  // namespace specula::scene
