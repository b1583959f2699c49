#pragma once
// Scene files (scenes/*.json, docs/scene-format.md): load one into an ECS world plus a
// SceneDescription of what is not an entity, validate it, and save it back.
//
//   LoadedScene scene = load_scene("scenes/cornell-mirror.json");  // InputError on bad input
//   scene.world.each<const Transform, const MeshInstance>(...);
//   save_scene(scene, "out.json");                                   // atomically
//
// Every error in a scene file is one InputError whose message reads
//   "<file>:<line>:<column>: <JSON pointer>: <what is wrong>"
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

#include "ecs/world.h"
#include "scene/components.h"
#include "scene/texture_settings.h"

namespace specula::scene {

// The only format version so far; a file without "version" is read as this one.
inline constexpr int kSceneFormatVersion = 1;

enum class AssetKind { Gltf, Image };

struct Asset {
  AssetKind kind = AssetKind::Gltf;
  std::filesystem::path path;  // absolute and lexically normal (resolved against the scene file)

  friend bool operator==(const Asset&, const Asset&) = default;
};

// Scene-wide settings that belong to no entity.
struct SceneSettings {
  glm::vec3 ambient{0.0f};   // linear RGB ambient term added to Lambert diffuse, each >= 0
  std::string camera;        // name of the entity to render from; empty: the first camera
  TextureSettings textures;  // block compression of the glTF textures at load

  friend bool operator==(const SceneSettings&, const SceneSettings&) = default;
};

struct SceneDescription {
  std::filesystem::path source;        // the file it was loaded from (empty when built in code)
  std::map<std::string, Asset> assets; // by asset name; names are unique across kinds
  SceneSettings settings;

  friend bool operator==(const SceneDescription&, const SceneDescription&) = default;
};

struct LoadedScene {
  ecs::World world;  // one entity per scene-file entity, spawned in file order
  SceneDescription description;
};

// Reads, validates and spawns a scene file. Throws InputError (see above) for any problem in the
// file, a missing asset file included; never leaves a half-built result.
LoadedScene load_scene(const std::filesystem::path& path);
// The same for text already in memory; `path` names it in messages and is the base that asset
// paths are resolved against.
LoadedScene load_scene_text(std::string_view text, const std::filesystem::path& path);

// Writes the world's named entities and the description as a scene file, atomically. Asset paths
// are written relative to the new file's directory. Throws std::invalid_argument when an entity
// has no Name, or a reference points at an entity without one.
void save_scene(const ecs::World& world, const SceneDescription& description,
                const std::filesystem::path& path);
inline void save_scene(const LoadedScene& scene, const std::filesystem::path& path) {
  save_scene(scene.world, scene.description, path);
}
// The text save_scene writes.
std::string scene_to_json(const ecs::World& world, const SceneDescription& description,
                          const std::filesystem::path& path);

// The camera to render from: settings.camera's entity, else the first entity (in index order)
// with a PerspectiveCamera, else kNullEntity.
ecs::Entity render_camera(const LoadedScene& scene);

// The live entity whose Name is `name`, or kNullEntity.
ecs::Entity find_entity(const ecs::World& world, std::string_view name);

}  // namespace specula::scene
