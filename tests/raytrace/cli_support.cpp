#include "cli_support.h"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <fstream>

namespace specula::raytrace::test {

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("specula_raytrace_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path scene_variant(const std::string& name, const std::filesystem::path& directory, bool diffuse,
                                    int extra_probes) {
  const std::filesystem::path scenes = std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes";
  std::ifstream in(scenes / (name + ".json"));
  nlohmann::json scene = nlohmann::json::parse(in);
  for (auto& kind : scene["assets"].items())
    for (auto& asset : kind.value().items()) {
      const std::filesystem::path p = asset.value().get<std::string>();
      if (p.is_relative()) asset.value() = (scenes / p).lexically_normal().string();
    }
  for (auto& entity : scene["entities"])
    if (diffuse && entity.contains("material_override")) {  // a matte dielectric instead of the mirror's metal
      nlohmann::json& o = entity["material_override"];
      if (o.contains("reflective")) o["metallic"] = 0.0, o["roughness"] = 1.0;
      o.erase("reflective");
    }
  for (int i = 0; i < extra_probes; ++i)
    scene["entities"].push_back({{"name", "probe_" + std::to_string(i)},
                                 {"transform", {{"translation", {-1.0 + 0.6 * i, 1.0 + 0.2 * i, 0.5 - 0.3 * i}}}},
                                 {"probe", {{"mapping", i % 2 == 0 ? "cube" : "octahedral"}, {"size", 8}}}});
  const std::filesystem::path out = directory / (name + (diffuse ? "-diffuse" : "") + ".json");
  std::ofstream(out) << scene.dump(2);
  return out;
}

}  // namespace specula::raytrace::test
