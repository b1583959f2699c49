#pragma once
// The ECS components of a scene (all plain structs with defaults; units next to each field), and
// the two small ones that have no header of their own: Name and MeshInstance. Scene files
// (docs/scene-format.md) spawn entities with these.
#include <filesystem>
#include <string>

#include "scene/animation.h"
#include "scene/camera.h"
#include "scene/environment.h"
#include "scene/light.h"
#include "scene/material_override.h"
#include "scene/probe.h"
#include "scene/projector.h"
#include "scene/transform.h"

namespace specula::scene {

// The entity's name, unique within a scene; scene files refer to entities by it.
struct Name {
  std::string value;

  friend bool operator==(const Name&, const Name&) = default;
};

// Draws a glTF asset: one node (with its children) or the asset's whole default scene.
struct MeshInstance {
  std::string asset;                // name of a glTF asset of the scene
  std::filesystem::path asset_path; // that asset's file, resolved against the scene file
  std::string node;                 // glTF node name; empty: the whole default scene
  bool lights = true;               // the file's KHR_lights_punctual lights, placed by their nodes

  friend bool operator==(const MeshInstance&, const MeshInstance&) = default;
};

}  // namespace specula::scene
