// `specula info --json` against the Khronos glTF-Validator: for every model the validator reports
// with zero errors, the four counts are the validator's `info` values.
#include <gtest/gtest.h>

#include "scene/gltf_import.h"
#include "scene/gltf_test_support.h"
#include "support/cli.h"
#include "support/files.h"

namespace specula::scene::test {
namespace {

using test_support::read_text;
using test_support::run_specula;

constexpr const char* kValidatorKeys[] = {"drawCallCount", "totalVertexCount", "totalTriangleCount", "materialCount"};
// assimp-testmodels 5.2.5 has 27 models without validator errors; fewer means the data changed.
constexpr std::size_t kMinValidModels = 20;

TEST(GltfCounts, EveryModelHasAValidatorReport) {
  ASSERT_EQ(missing_data_message(), "");
  for (const auto& file : model_files())
    EXPECT_FALSE(report_for(file).is_null()) << file << ": no report; regenerate them (tools/gltf-validator/README.md)";
}

TEST(GltfCounts, InfoJsonMatchesValidatorForEveryErrorFreeModel) {
  ASSERT_EQ(missing_data_message(), "");
  std::size_t checked = 0;
  for (const auto& file : model_files()) {
    const auto report = report_for(file);
    if (report.is_null() || report["issues"]["numErrors"] != 0) continue;
    const auto run = run_specula({"info", "--json", (kModelDir / file).string()});
    ASSERT_EQ(run.exit_code, 0) << file << ": " << run.output();
    // Warnings go to stderr; stdout is the JSON object.
    const auto json = nlohmann::json::parse(run.out);
    for (const char* key : kValidatorKeys) EXPECT_EQ(json.at(key), report["info"].at(key)) << file << ": " << key;
    ++checked;
  }
  EXPECT_GE(checked, kMinValidModels);
}

// The library gives the same numbers without the command line, and the extra counts are the sizes
// of the document's arrays (read here with nlohmann::json, independently of tinygltf).
TEST(GltfCounts, ImporterStatsCountDocumentArrays) {
  ASSERT_EQ(missing_data_message(), "");
  const auto file = kModelDir / "2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  const auto scene = import_gltf(file, {.decode_images = false});
  const auto report = report_for("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
  EXPECT_EQ(scene.stats.draw_call_count, report["info"]["drawCallCount"]);
  EXPECT_EQ(scene.stats.total_triangle_count, report["info"]["totalTriangleCount"]);
  const auto gltf = nlohmann::json::parse(read_text(kModelDir / "BoxTextured-glTF/BoxTextured.gltf"));
  const auto box = import_gltf(kModelDir / "BoxTextured-glTF/BoxTextured.gltf");
  EXPECT_EQ(box.stats.node_count, std::int64_t(gltf["nodes"].size()));
  EXPECT_EQ(box.stats.mesh_count, std::int64_t(gltf["meshes"].size()));
  EXPECT_EQ(box.stats.texture_count, std::int64_t(gltf["textures"].size()));
}

}  // namespace
}  // namespace specula::scene::test
