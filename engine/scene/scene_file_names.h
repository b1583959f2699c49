#pragma once
// The words a scene file uses for enum values, shared by the reader and the writer so that the
// two cannot drift apart. Each table is indexed by the enum's value.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "envmap/mapping.h"
#include "scene/light.h"
#include "scene/probe.h"
#include "scene/projector.h"
#include "scene/texture_settings.h"

namespace specula::scene {

inline constexpr std::array<std::string_view, 3> kLightTypeNames = {"directional", "point", "spot"};
inline constexpr std::array<std::string_view, 4> kProbeUpdateNames = {"every_frame", "once", "time_sliced",
                                                                      "on_change"};
// In ProbeRender order.
inline constexpr std::array<std::string_view, 4> kProbeRenderNames = {"default", "direct", "from_cube", "traced"};
inline constexpr std::array<std::string_view, 4> kAntiProjectionNames = {"none", "reject", "clamp", "frustum"};
// In TextureCompression order.
inline constexpr std::array<std::string_view, 7> kTextureCompressionNames = {"none", "auto", "bc1", "bc3",
                                                                             "bc4", "bc5", "bc7"};
inline constexpr std::array<std::string_view, 3> kTextureQualityNames = {"fast", "normal", "best"};
// envmap::mapping_name of each of envmap::kAllMappings, in that order.
inline const std::array<std::string_view, envmap::kAllMappings.size()>& mapping_names_table() {
  static const auto table = [] {
    std::array<std::string_view, envmap::kAllMappings.size()> names{};
    for (std::size_t i = 0; i < names.size(); ++i) names[i] = envmap::mapping_name(envmap::kAllMappings[i]);
    return names;
  }();
  return table;
}

template <std::size_t N, class Enum>
std::string_view name_of(const std::array<std::string_view, N>& names, Enum value) {
  return names[static_cast<std::size_t>(value)];
}

// The value a table names `name`; nullopt for a word the table lacks.
template <class Enum, std::size_t N>
std::optional<Enum> value_named(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return static_cast<Enum>(i);
  return std::nullopt;
}

}  // namespace specula::scene
