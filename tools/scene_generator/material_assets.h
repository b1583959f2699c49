#pragma once
// The assets of docs/materials.md, each using a glTF material or light feature the shading model
// reads, made here because Debian's assimp-testmodels has no glTF sample model using them:
//   glow.png       a 64 x 32 sRGB pattern for an emissive texture
//   emissive.gltf  emission as a scene's only light: three cubes with one emissiveFactor at
//                  KHR_materials_emissive_strength 1, 2 and 4, a backdrop with glow.png as its
//                  emissive texture, and a floor that emits nothing
//   lamps.gltf     KHR_lights_punctual (a directional, a point with range, a spot with cones) over
//                  COLOR_0 in each encoding glTF allows: a floor (floats), a box (normalized bytes,
//                  RGB), a box (normalized shorts, RGBA), a checker-textured sphere (floats)
#include <filesystem>

namespace specula::tools {

// Writes ASSETS_DIR/glow.png, ASSETS_DIR/emissive.gltf and ASSETS_DIR/lamps.gltf (+ .bin); lamps.gltf
// reads ASSETS_DIR/checker.png.
void write_material_assets(const std::filesystem::path& assets_dir);

}  // namespace specula::tools
