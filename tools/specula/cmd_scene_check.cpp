// `specula scene-check FILE [--json]`: loads and validates a scene file (docs/scene-format.md) and
// prints what it holds (docs/commands/scene-check.md). A bad file prints its one error line and
// exits 2, like every other command given bad input.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <memory>
#include <string>

#include "command_registry.h"
#include "scene/scene_file.h"

namespace {

using specula::scene::LoadedScene;

nlohmann::ordered_json summary(const LoadedScene& scene) {
  namespace s = specula::scene;
  const auto& world = scene.world;
  std::size_t gltf = 0;
  for (const auto& [name, asset] : scene.description.assets) gltf += asset.kind == s::AssetKind::Gltf ? 1 : 0;
  std::string environment;
  for (const auto e : world.entities_with<s::Environment>()) environment = world.get<s::Name>(e).value;
  return {{"entities", world.entity_count()},
          {"gltfAssets", gltf},
          {"imageAssets", scene.description.assets.size() - gltf},
          {"meshInstances", world.count<s::MeshInstance>()},
          {"materialOverrides", world.count<s::MaterialOverride>()},
          {"cameras", world.count<s::PerspectiveCamera>()},
          {"lights", world.count<s::Light>()},
          {"probes", world.count<s::EnvironmentProbe>()},
          {"projectors", world.count<s::Projector>()},
          {"animations", world.count<s::Animation>()},
          {"environment", environment},
          {"camera", scene.description.settings.camera}};
}

int run_scene_check(const std::string& file, bool json) {
  const LoadedScene scene = specula::scene::load_scene(file);  // InputError reaches main: exit 2
  const auto counts = summary(scene);
  if (json) {
    fmt::print("{}\n", counts.dump(2));
    return 0;
  }
  fmt::print("{}: valid scene\n", file);
  for (const auto& [key, value] : counts.items())
    fmt::print("  {:<18} {}\n", key, value.is_string() ? value.get<std::string>() : value.dump());
  return 0;
}

const specula::cli::SpeculaCommand kSceneCheck([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("scene-check", "Load and validate a scene file and summarise it");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("FILE", *file, "scene file (.json, docs/scene-format.md)")->required();
  cmd->add_flag("--json", *json, "print the summary as one JSON object");
  cmd->callback([file, json, &exit_code] { exit_code = run_scene_check(*file, *json); });
});

}  // namespace
