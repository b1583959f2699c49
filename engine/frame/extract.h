#pragma once
// Extract: the ECS world and the scene description -> one FrameData of plain values (Bevy's
// extract step, kept short). Nothing in the result points back into the world.
//
//   frame::AssetCache assets;
//   frame::apply_animation(scene.world, t);        // animated Transforms first
//   frame::FrameData frame = frame::extract_frame(scene.world, scene.description, assets,
//                                                   {.time_seconds = t, .width = 640, .height = 360});
#include <cstdint>
#include <string>

#include "ecs/world.h"
#include "frame/asset_cache.h"
#include "frame/frame_data.h"
#include "scene/scene_file.h"

namespace specula::frame {

struct ExtractOptions {
  uint64_t frame_index = 0;
  float time_seconds = 0.0f;
  uint32_t width = 640, height = 360;  // pixels of the image the camera renders
  std::string camera;                  // entity name; empty: settings.camera, else the first camera
};

// Draw items follow entity order (ascending entity index = scene-file order), and within an
// entity the glTF node order (depth first from the roots, or from the instanced node) and the
// primitive order. A MeshInstance's primitive is placed at entity world * the node's world in its
// file. Throws InputError for a camera name that names no camera, a scene without a camera, or a
// glTF node name the asset lacks.
FrameData extract_frame(const ecs::World& world, const scene::SceneDescription& description, AssetCache& assets,
                        const ExtractOptions& options);

// The asset's material `index` (scene::kNoMaterial: the glTF default) with `override` applied.
scene::Material resolve_material(const scene::ImportedScene& asset, int index, const scene::MaterialOverride* override);

}  // namespace specula::frame
