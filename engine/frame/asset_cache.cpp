#include "frame/asset_cache.h"

#include <stdexcept>

#include "frame/frustum.h"
#include "scene/components.h"
#include "scene/gltf_import.h"

namespace specula::frame {

std::shared_ptr<const scene::ImportedScene> AssetCache::gltf(const std::filesystem::path& path) {
  const std::filesystem::path key = path.lexically_normal();
  auto it = gltf_.find(key);
  if (it == gltf_.end()) {
    Entry entry{std::make_shared<const scene::ImportedScene>(scene::import_gltf(key)), {}};
    for (const scene::Mesh& mesh : entry.scene->meshes) {
      auto& per_mesh = entry.bounds.emplace_back();
      for (const scene::Primitive& p : mesh.primitives) per_mesh.push_back(bounds_of(p.positions));
    }
    it = gltf_.emplace(key, std::move(entry)).first;
    by_asset_[it->second.scene.get()] = &it->second;
  }
  return it->second.scene;
}

const std::vector<std::vector<Aabb>>& AssetCache::primitive_bounds(const scene::ImportedScene& asset) const {
  const auto it = by_asset_.find(&asset);
  if (it == by_asset_.end()) throw std::logic_error("AssetCache::primitive_bounds: asset not from this cache");
  return it->second->bounds;
}

void import_assets(const ecs::World& world, AssetCache& assets) {
  world.each<const scene::MeshInstance>([&](ecs::Entity, const scene::MeshInstance& instance) { assets.gltf(instance.asset_path); });
}

}  // namespace specula::frame
