#pragma once
// Reading each component of a scene-file entity from JSON (docs/scene-format.md lists the keys).
// Each reader checks types, ranges and references within the component; checks that need the
// whole world (parent cycles, a reflective surface's probe) are in scene_file_load.cpp.
#include <string>
#include <string_view>
#include <unordered_map>

#include "ecs/entity.h"
#include "scene/components.h"
#include "scene/scene_file.h"
#include "scene/scene_file_fields.h"

namespace specula::scene {

// What component readers need besides the values: the entity names and the asset table.
class SceneContext {
 public:
  SceneContext(SceneFields fields, const SceneDescription& description)
      : fields_(std::move(fields)), description_(description) {}

  const SceneFields& fields() const { return fields_; }
  const SceneDescription& description() const { return description_; }

  // Records a name; false when it is already taken.
  bool add_entity_name(const std::string& name, ecs::Entity entity) {
    return names_.emplace(name, entity).second;
  }
  // The entity named by the string at `field`; an unknown name throws with a suggestion.
  ecs::Entity entity(const Field& field) const;
  // The asset named by the string at `field`, which must be of `kind`.
  const Asset& asset(const Field& field, AssetKind kind) const;

 private:
  SceneFields fields_;
  const SceneDescription& description_;
  std::unordered_map<std::string, ecs::Entity> names_;
};

Transform read_transform(const SceneContext& context, const Field& field);
MeshInstance read_mesh_instance(const SceneContext& context, const Field& field);
MaterialOverride read_material_override(const SceneContext& context, const Field& field);
PerspectiveCamera read_camera(const SceneContext& context, const Field& field);
Light read_light(const SceneContext& context, const Field& field);
Environment read_environment(const SceneContext& context, const Field& field);
EnvironmentProbe read_probe(const SceneContext& context, const Field& field);
Projector read_projector(const SceneContext& context, const Field& field);
// Keyframes that omit translation or rotation take them from `base` (the entity's Transform).
Animation read_animation(const SceneContext& context, const Field& field, const Transform& base);

}  // namespace specula::scene
