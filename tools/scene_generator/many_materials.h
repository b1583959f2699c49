#pragma once
// scenes/many-materials.json and its assets (docs/atlases.md): 1,000 objects with 100 distinct
// textured materials, for measuring what batching saves. The textures have mixed sizes (powers
// of two and not, square and not), some repeat or mirror across their objects (uv up to 2), some
// are alpha-masked cut-outs; three mirrors read one every-frame cube probe.
#include <filesystem>

namespace specula::tools {

// Writes ASSETS_DIR/many-materials/*.png, ASSETS_DIR/many-materials.gltf (+ .bin) and the scene
// file `scene_file`, which names the assets relative to itself.
void write_many_materials(const std::filesystem::path& assets_dir, const std::filesystem::path& scene_file);

}  // namespace specula::tools
