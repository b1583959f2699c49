#include "envmap/mapping.h"

#include <algorithm>
#include <cmath>

namespace specula::envmap {

namespace {
struct NamedMapping {
  Mapping mapping;
  std::string_view name;
};
constexpr std::array<NamedMapping, 8> kNames = {{{Mapping::Cylindrical, "cylindrical"},
                                                 {Mapping::CylindricalAtan, "cylindrical-atan"},
                                                 {Mapping::Hemispherical, "hemispherical"},
                                                 {Mapping::Spherical, "spherical"},
                                                 {Mapping::Cube, "cube"},
                                                 {Mapping::DualParaboloid, "dual-paraboloid"},
                                                 {Mapping::Equirect, "equirect"},
                                                 {Mapping::Octahedral, "octahedral"}}};
}  // namespace

std::string_view mapping_name(Mapping mapping) {
  for (const auto& n : kNames)
    if (n.mapping == mapping) return n.name;
  return "unknown";
}

std::optional<Mapping> parse_mapping(std::string_view name) {
  for (const auto& n : kNames)
    if (n.name == name) return n.mapping;
  return std::nullopt;
}

std::string mapping_names() {
  std::string all;
  for (const auto& n : kNames) {
    if (!all.empty()) all += ", ";
    all += n.name;
  }
  return all;
}

int layer_count(Mapping mapping) {
  switch (mapping) {
    case Mapping::Cube: return 6;
    case Mapping::DualParaboloid: return 2;
    default: return 1;
  }
}

bool is_disc_map(Mapping mapping) {
  return mapping == Mapping::Hemispherical || mapping == Mapping::Spherical ||
         mapping == Mapping::DualParaboloid;
}

bool uv_in_use(Mapping mapping, const glm::dvec2& uv) {
  return !is_disc_map(mapping) || glm::dot(uv - 0.5, uv - 0.5) <= 0.25;
}

bool is_panorama(Mapping mapping) {
  return mapping == Mapping::Equirect || mapping == Mapping::Cylindrical ||
         mapping == Mapping::CylindricalAtan;
}

LayerExtent layer_extent(Mapping mapping, int size) {
  return is_panorama(mapping) ? LayerExtent{2 * size, size} : LayerExtent{size, size};
}

int size_for_texel_count(Mapping mapping, double texel_count) {
  const double texels_per_size_squared = (is_panorama(mapping) ? 2.0 : 1.0) * layer_count(mapping);
  return std::max(1, int(std::lround(std::sqrt(texel_count / texels_per_size_squared))));
}

}  // namespace specula::envmap
