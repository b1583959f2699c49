// `specula info FILE [--json]`: imports a glTF file and prints its counts (docs/commands/info.md).
// The four validator counts mean what the Khronos glTF-Validator's report `info` fields mean.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "command_registry.h"
#include "scene/gltf_import.h"

namespace {

nlohmann::json stats_json(const specula::scene::GltfStats& s) {
  return {{"drawCallCount", s.draw_call_count}, {"totalVertexCount", s.total_vertex_count},
          {"totalTriangleCount", s.total_triangle_count}, {"materialCount", s.material_count},
          {"nodeCount", s.node_count}, {"meshCount", s.mesh_count}, {"textureCount", s.texture_count}};
}

void print_summary(const std::string& file, const specula::scene::ImportedScene& scene) {
  const auto& s = scene.stats;
  std::size_t imported_triangles = 0;
  for (const auto& mesh : scene.meshes)
    for (const auto& p : mesh.primitives) imported_triangles += p.triangle_count();
  fmt::print("{}\n", file);
  fmt::print("  draw calls (primitives)  {}\n", s.draw_call_count);
  fmt::print("  vertices                 {}\n", s.total_vertex_count);
  fmt::print("  triangles                {} ({} imported as triangle lists)\n", s.total_triangle_count, imported_triangles);
  fmt::print("  materials                {}\n", s.material_count);
  fmt::print("  nodes                    {} ({} roots)\n", s.node_count, scene.root_nodes.size());
  fmt::print("  meshes                   {}\n", s.mesh_count);
  fmt::print("  textures                 {} ({} images)\n", s.texture_count, scene.images.size());
  fmt::print("  cameras                  {}\n", scene.cameras.size());
}

int run_info(const std::string& file, bool json) {
  const auto scene = specula::scene::import_gltf(file);  // InputError reaches main: "error: ...", exit 2
  for (const auto& warning : scene.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  if (json) {
    fmt::print("{}\n", stats_json(scene.stats).dump(2));
  } else {
    print_summary(file, scene);
  }
  return 0;
}

const specula::cli::SpeculaCommand kInfo([](CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("info", "Summarise a glTF file (.gltf or .glb)");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("FILE", *file, "glTF or GLB file")->required();
  cmd->add_flag("--json", *json, "print the counts as JSON (keys as in the glTF-Validator's report info)");
  cmd->callback([file, json, &exit_code] { exit_code = run_info(*file, *json); });
});

}  // namespace
