// load_scene: JSON text → validated ECS world and SceneDescription (docs/scene-format.md).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "scene/json_parser.h"
#include "scene/scene_file.h"
#include "scene/scene_file_components.h"
#include "scene/scene_file_names.h"

namespace specula::scene {

namespace {

// Scene files list entities and asset paths, never geometry: anything larger is not one.
constexpr std::uintmax_t kMaxSceneFileBytes = 64u << 20;

// The keys of one entity: its name and one key per component (docs/scene-format.md).
constexpr std::array<std::string_view, 10> kEntityKeys = {"name", "transform", "mesh", "material_override", "camera",
                                                          "light", "environment", "probe", "projector", "animation"};

// What pass 2 leaves for the checks that need every entity.
struct EntitySites {
  std::optional<Field> parent;        // /entities/i/transform/parent
  std::optional<Field> probe;         // /entities/i/material_override/reflective/probe
  std::optional<Field> box_parallax;  // /entities/i/material_override/reflective/box_parallax
};

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& relative) {
  return (base / std::filesystem::path(relative)).lexically_normal();
}

void read_assets(const SceneFields& f, const Field& field, const std::filesystem::path& base,
                 SceneDescription& description) {
  const ObjectFields assets(f, field, {"gltf", "images"});
  for (const auto& [key, kind] : {std::pair{"gltf", AssetKind::Gltf}, std::pair{"images", AssetKind::Image}}) {
    const auto group = assets.get(key);
    if (!group) continue;
    f.expect_kind(*group, JsonValue::Kind::Object);
    for (const auto& entry : group->value->members) {
      const Field path_field{&entry.value, json_pointer_child(group->pointer, entry.key)};
      if (entry.key.empty()) f.fail_at(entry.key_position, path_field.pointer, "an asset name must not be empty");
      if (description.assets.contains(entry.key))
        f.fail_at(entry.key_position, path_field.pointer,
                  fmt::format("asset name \"{}\" is used twice (names are shared by glTF files and images)", entry.key));
      const Asset asset{kind, resolve(base, f.non_empty_string(path_field))};
      std::error_code error;
      if (!std::filesystem::is_regular_file(asset.path, error))
        f.fail(path_field, fmt::format("asset file not found: {}", asset.path.string()));
      description.assets.emplace(entry.key, asset);
    }
  }
}

// Pass 3: a parent chain that comes back to where it started would make world transforms
// undefined. Each chain is walked once (marking), so this is linear in the number of entities.
void check_parent_cycles(const SceneFields& f, const ecs::World& world, const std::vector<ecs::Entity>& entities,
                         const std::vector<EntitySites>& sites) {
  std::unordered_map<ecs::Entity, std::size_t> file_index;
  for (std::size_t i = 0; i < entities.size(); ++i) file_index.emplace(entities[i], i);
  enum class Mark { Unvisited, OnPath, Done };
  std::vector<Mark> marks(entities.size(), Mark::Unvisited);
  for (std::size_t start = 0; start < entities.size(); ++start) {
    std::vector<std::size_t> path;
    for (std::size_t at = start; marks[at] != Mark::Done;) {
      if (marks[at] == Mark::OnPath) {  // the chain came back: path.back()'s parent closes it
        std::string chain;
        for (auto it = std::find(path.begin(), path.end(), at); it != path.end(); ++it)
          chain += world.get<Name>(entities[*it]).value + " -> ";
        f.fail(*sites[path.back()].parent, fmt::format("parent cycle: {}{}", chain, world.get<Name>(entities[at]).value));
      }
      marks[at] = Mark::OnPath;
      path.push_back(at);
      const auto* t = world.try_get<Transform>(entities[at]);
      if (t == nullptr || t->parent.is_null()) break;
      at = file_index.at(t->parent);
    }
    for (const std::size_t i : path) marks[i] = Mark::Done;
  }
}

// Pass 3: a reflective surface's probe must be a probe, with a box when it asks for parallax.
void check_probe_references(const SceneFields& f, const ecs::World& world, const std::vector<ecs::Entity>& entities,
                            const std::vector<EntitySites>& sites) {
  for (std::size_t i = 0; i < entities.size(); ++i) {
    if (!sites[i].probe) continue;
    const auto& reflective = *world.get<MaterialOverride>(entities[i]).reflective;
    const auto* probe = world.try_get<EnvironmentProbe>(reflective.probe);
    const std::string& name = sites[i].probe->value->string;
    f.check(probe != nullptr, *sites[i].probe, fmt::format("entity \"{}\" has no probe component", name));
    if (reflective.box_parallax)
      f.check(probe->parallax_box.has_value(), *sites[i].box_parallax,
              fmt::format("box_parallax needs a parallax_box on probe \"{}\"", name));
  }
}

TextureSettings read_texture_settings(const SceneFields& f, const Field& field) {
  const ObjectFields object(f, field, {"compression", "psnr_db", "quality"});
  TextureSettings t;
  if (const auto v = object.get("compression")) {
    const std::size_t i = f.choice(*v, kTextureCompressionNames);
    t.compression = static_cast<TextureCompression>(i);
  }
  if (const auto v = object.get("psnr_db")) t.psnr_db = f.number(*v, {0.0, 100.0, false, true});
  if (const auto v = object.get("quality")) t.quality = static_cast<TextureQuality>(f.choice(*v, kTextureQualityNames));
  return t;
}

void read_settings(const SceneContext& context, const Field& field, const ecs::World& world,
                   SceneSettings& settings) {
  const SceneFields& f = context.fields();
  const ObjectFields object(f, field, {"ambient", "camera", "textures"});
  if (const auto v = object.get("ambient")) settings.ambient = f.vec3(*v, kNonNegative);
  if (const auto v = object.get("textures")) settings.textures = read_texture_settings(f, *v);
  if (const auto v = object.get("camera")) {
    const ecs::Entity camera = context.entity(*v);
    f.check(world.has<PerspectiveCamera>(camera), *v, fmt::format("entity \"{}\" has no camera", v->value->string));
    settings.camera = v->value->string;
  }
}

}  // namespace

LoadedScene load_scene_text(std::string_view text, const std::filesystem::path& path) {
  const std::string file = path.string();
  const JsonValue root = parse_json_with_positions(text, file);
  LoadedScene scene;
  scene.description.source = path;
  SceneContext context(SceneFields(file), scene.description);
  const SceneFields& f = context.fields();
  const ObjectFields top(f, Field{&root, ""}, {"version", "assets", "settings", "entities"});
  if (const auto v = top.get("version")) {
    f.expect_kind(*v, JsonValue::Kind::Number);
    f.check(v->value->number == kSceneFormatVersion, *v,
            fmt::format("unsupported version {} (this build reads version {})", v->value->number, kSceneFormatVersion));
  }
  const std::filesystem::path base = std::filesystem::absolute(path).parent_path();
  if (const auto v = top.get("assets")) read_assets(f, *v, base, scene.description);

  std::vector<Field> items;
  if (const auto v = top.get("entities")) items = f.elements(*v);
  // Pass 1: spawn every entity and record its name, so that references may point forwards.
  std::vector<ecs::Entity> entities;
  std::vector<std::string> names;
  for (const auto& item : items) {
    const ObjectFields entity(f, item, kEntityKeys);
    const Field name = entity.required("name");
    const ecs::Entity e = scene.world.spawn();
    if (!context.add_entity_name(f.non_empty_string(name), e)) {
      const auto first = std::find(names.begin(), names.end(), name.value->string) - names.begin();
      const TextPosition at = items[static_cast<std::size_t>(first)].value->find("name")->position;
      f.fail(name, fmt::format("duplicate entity name \"{}\" (first used at line {}, column {})",
                               name.value->string, at.line, at.column));
    }
    entities.push_back(e);
    names.push_back(name.value->string);
  }
  // Pass 2: read the components; references resolve to the entities of pass 1.
  std::vector<EntitySites> sites(items.size());
  std::optional<Field> environment_site;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const ObjectFields entity(f, items[i], kEntityKeys);
    const ecs::Entity e = entities[i];
    ecs::World& w = scene.world;
    w.insert(e, Name{names[i]});
    if (const auto v = entity.get("transform")) {
      w.insert(e, read_transform(context, *v));
      sites[i].parent = member(*v, "parent");
    }
    if (const auto v = entity.get("mesh")) w.insert(e, read_mesh_instance(context, *v));
    if (const auto v = entity.get("material_override")) {
      MaterialOverride m = read_material_override(context, *v);
      if (m.reflective && !m.reflective->probe.is_null()) {
        const Field reflective = *member(*v, "reflective");
        sites[i].probe = member(reflective, "probe");
        sites[i].box_parallax = member(reflective, "box_parallax");
      }
      w.insert(e, std::move(m));
    }
    if (const auto v = entity.get("camera")) w.insert(e, read_camera(context, *v));
    if (const auto v = entity.get("light")) w.insert(e, read_light(context, *v));
    if (const auto v = entity.get("environment")) {
      if (environment_site)
        f.fail(*v, fmt::format("a scene has one environment, and {} already has it", environment_site->pointer));
      environment_site = *v;
      w.insert(e, read_environment(context, *v));
    }
    if (const auto v = entity.get("probe")) w.insert(e, read_probe(context, *v));
    if (const auto v = entity.get("projector")) w.insert(e, read_projector(context, *v));
    if (const auto v = entity.get("animation")) {
      const auto* t = w.try_get<Transform>(e);
      f.check(t != nullptr, *v, "an animated entity needs a transform");
      w.insert(e, read_animation(context, *v, *t));
    }
  }
  // Pass 3: checks across entities.
  if (!entities.empty()) check_parent_cycles(f, scene.world, entities, sites);
  check_probe_references(f, scene.world, entities, sites);
  if (const auto v = top.get("settings")) read_settings(context, *v, scene.world, scene.description.settings);
  return scene;
}

LoadedScene load_scene(const std::filesystem::path& path) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) throw InputError(path.string(), fmt::format("cannot read scene file: {}", error.message()));
  if (size > kMaxSceneFileBytes)
    throw InputError(path.string(), fmt::format("a scene file is at most {} bytes, this one has {}",
                                                kMaxSceneFileBytes, size));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), fmt::format("cannot open scene file: {}", std::strerror(errno)));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return load_scene_text(text, path);
}

ecs::Entity render_camera(const LoadedScene& scene) {
  if (!scene.description.settings.camera.empty()) return find_entity(scene.world, scene.description.settings.camera);
  for (const ecs::Entity e : scene.world.entities())
    if (scene.world.has<PerspectiveCamera>(e)) return e;
  return ecs::kNullEntity;
}

ecs::Entity find_entity(const ecs::World& world, std::string_view name) {
  for (const ecs::Entity e : world.entities_with<Name>())
    if (world.get<Name>(e).value == name) return e;
  return ecs::kNullEntity;
}

}  // namespace specula::scene
