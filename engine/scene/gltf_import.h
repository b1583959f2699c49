#pragma once
// glTF 2.0 import (.gltf with external or data-URI resources, and .glb) into plain data.
//
//   specula::scene::ImportedScene scene = specula::scene::import_gltf("models/Box.glb");
//   for (const auto& node : scene.nodes)
//     if (node.mesh >= 0) draw(scene.meshes[node.mesh], node.world);
//
// Bad input throws specula::InputError whose message is one line naming the file and the JSON
// pointer of the offending value, e.g. "Box.gltf: /accessors/3/count: ...". The checks cover what
// the Khronos glTF-Validator reports as structural errors (docs/gltf-import.md lists them).
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "scene/gltf_scene.h"

namespace specula::scene {

struct GltfImportOptions {
  bool decode_images = true;  // false: images are checked for presence but not decoded (fast `info`)
  bool generate_mips = true;  // false: each ImportedImage holds only its level 0
};

ImportedScene import_gltf(const std::filesystem::path& file, const GltfImportOptions& options = {});
// A .gltf or .glb already in memory (the fuzz targets' entry): `name` stands for the file in
// messages, and relative URIs resolve against `base_dir`.
ImportedScene import_gltf_bytes(std::span<const std::uint8_t> bytes, const std::string& name,
                                const std::filesystem::path& base_dir, const GltfImportOptions& options = {});

}  // namespace specula::scene
