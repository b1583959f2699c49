// KHR_lights_punctual: the file's lights, which nodes place. The JSON check (gltf_json_check.cpp)
// has held every value to the extension's schema, so the tinygltf values read here are valid.
#include <glm/trigonometric.hpp>

#include "scene/gltf_convert.h"

namespace specula::scene::detail {

std::vector<Light> convert_lights(const ConvertContext& context) {
  std::vector<Light> lights;
  for (const auto& l : context.model.lights) {
    Light out;
    out.type = l.type == "directional" ? LightType::Directional : l.type == "spot" ? LightType::Spot : LightType::Point;
    for (int k = 0; k < 3 && k < int(l.color.size()); ++k) out.color[k] = float(l.color[std::size_t(k)]);
    // The extension's units are ours: lux for directional, candela for point and spot.
    out.intensity = float(l.intensity);
    if (l.type != "directional" && l.range > 0.0) out.range = float(l.range);
    if (out.type == LightType::Spot) {
      out.inner_cone_degrees = glm::degrees(float(l.spot.innerConeAngle));
      out.outer_cone_degrees = glm::degrees(float(l.spot.outerConeAngle));
    }
    lights.push_back(out);
  }
  return lights;
}

int node_light(const tinygltf::Node& node) {
  const auto it = node.extensions.find("KHR_lights_punctual");
  if (it == node.extensions.end() || !it->second.Has("light")) return -1;
  return it->second.Get("light").GetNumberAsInt();
}

}  // namespace specula::scene::detail
