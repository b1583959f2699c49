#pragma once
// Imported glTF assets shared by every entity and frame that uses them: each file is imported
// once and then immutable, so draw items hold a shared_ptr to it instead of copying geometry.
// The object-space bounds of every primitive are computed once at import, for culling.
#include <filesystem>
#include <map>
#include <memory>
#include <vector>

#include "ecs/world.h"
#include "frame/frame_data.h"
#include "scene/gltf_scene.h"

namespace specula::frame {

class AssetCache {
 public:
  // The imported file, importing it on first use. Throws InputError like scene::import_gltf.
  std::shared_ptr<const scene::ImportedScene> gltf(const std::filesystem::path& path);
  // bounds[mesh][primitive] in object space, of an asset returned by gltf().
  const std::vector<std::vector<Aabb>>& primitive_bounds(const scene::ImportedScene& asset) const;
  std::size_t size() const { return gltf_.size(); }

 private:
  struct Entry {
    std::shared_ptr<const scene::ImportedScene> scene;
    std::vector<std::vector<Aabb>> bounds;
  };
  std::map<std::filesystem::path, Entry> gltf_;
  std::map<const scene::ImportedScene*, const Entry*> by_asset_;
};

// The import stage of a frame: every glTF file a MeshInstance of `world` names, imported now if it
// is new (entities spawned since the last frame included), so extraction finds them imported.
// (extract_frame still imports on a miss, for callers that extract without SceneFrames.)
// Throws InputError like scene::import_gltf.
void import_assets(const ecs::World& world, AssetCache& assets);

}  // namespace specula::frame
