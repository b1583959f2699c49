// What the importer produces: topology conversion, generated normals, sparse accessors, materials,
// cameras, images with mips, and node transforms. References are the files' own JSON (read with
// nlohmann::json), the validator's reports, and values worked out by hand in the comments.
#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "scene/gltf_import.h"
#include "scene/gltf_test_support.h"
#include "support/files.h"

namespace specula::scene::test {
namespace {

using test_support::read_text;

constexpr float kTolerance = 1e-5f;
const std::string kModes = "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_";

std::size_t imported_triangles(const ImportedScene& scene) {
  std::size_t n = 0;
  for (const auto& mesh : scene.meshes)
    for (const auto& p : mesh.primitives) n += p.triangle_count();
  return n;
}

// Modes 04-06 and 11-15 are strips, fans and lists of one square facing +z (the generator's sample
// images show it front-facing, so counter-clockwise): converted lists keep the validator's triangle
// count and the generated flat normals point at the viewer.
TEST(GltfImport, StripsAndFansBecomeCounterClockwiseTriangleLists) {
  ASSERT_EQ(missing_data_message(), "");
  for (const char* number : {"04", "05", "06", "11", "12", "13", "14", "15"}) {
    const std::string relative = kModes + number + ".gltf";
    const auto scene = import_gltf(kModelDir / relative);
    EXPECT_EQ(std::int64_t(imported_triangles(scene)), report_for(relative)["info"]["totalTriangleCount"].get<std::int64_t>()) << relative;
    for (const auto& p : scene.meshes.at(0).primitives) {
      EXPECT_TRUE(p.normals_generated) << relative;
      for (const auto& n : p.normals) EXPECT_NEAR(n.z, 1.0f, kTolerance) << relative;
      for (auto index : p.indices) EXPECT_LT(index, p.positions.size());
    }
  }
}

TEST(GltfImport, PointsAndLinesAreSkippedWithAWarning) {
  ASSERT_EQ(missing_data_message(), "");
  for (const char* number : {"00", "01", "02", "03", "07", "08", "09", "10"}) {
    const auto scene = import_gltf(kModelDir / (kModes + number + ".gltf"));
    EXPECT_TRUE(scene.meshes.at(0).primitives.empty()) << number;
    EXPECT_EQ(scene.warnings.size(), 1u) << number;
    EXPECT_EQ(scene.stats.draw_call_count, 1) << number;  // still counted, as the validator does
  }
}

TEST(GltfImport, BinaryEmbeddedAndSeparateFilesGiveTheSameGeometry) {
  ASSERT_EQ(missing_data_message(), "");
  const auto separate = import_gltf(kModelDir / "BoxTextured-glTF/BoxTextured.gltf");
  for (const char* other : {"BoxTextured-glTF-Binary/BoxTextured.glb", "BoxTextured-glTF-Embedded/BoxTextured.gltf"}) {
    const auto scene = import_gltf(kModelDir / other);
    const auto& a = separate.meshes.at(0).primitives.at(0);
    const auto& b = scene.meshes.at(0).primitives.at(0);
    EXPECT_EQ(a.positions, b.positions) << other;
    EXPECT_EQ(a.uv0, b.uv0) << other;
    EXPECT_EQ(a.indices, b.indices) << other;
    EXPECT_EQ(separate.images.at(0).mips.at(0).rgba8, scene.images.at(0).mips.at(0).rgba8) << other;
  }
}

TEST(GltfImport, ImagesHaveAFullMipChainAndBaseColourIsSrgb) {
  ASSERT_EQ(missing_data_message(), "");
  const auto scene = import_gltf(kModelDir / "BoxTextured-glTF/BoxTextured.gltf");
  ASSERT_EQ(scene.images.size(), 1u);
  const auto& image = scene.images[0];
  EXPECT_EQ(image.color_space, ColorSpace::Srgb);
  const int largest = std::max(image.width(), image.height());
  EXPECT_EQ(int(image.mips.size()), int(std::floor(std::log2(largest))) + 1);
  EXPECT_EQ(image.mips.back().width, 1);
  EXPECT_EQ(image.mips.back().height, 1);
  for (std::size_t level = 1; level < image.mips.size(); ++level) {
    EXPECT_EQ(image.mips[level].width, std::max(1, image.mips[level - 1].width / 2));
    EXPECT_EQ(image.mips[level].rgba8.size(), std::size_t(image.mips[level].width) * image.mips[level].height * 4);
  }
  EXPECT_EQ(scene.materials.at(0).base_color_texture.texture, 0);
}

TEST(GltfImport, TextureTransformAndSamplerFollowTheJson) {
  ASSERT_EQ(missing_data_message(), "");
  const auto path = kModelDir / "textureTransform/TextureTransformTest.gltf";
  const auto json = nlohmann::json::parse(read_text(path));
  const auto scene = import_gltf(path);
  ASSERT_EQ(scene.materials.size(), json["materials"].size());
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    const auto& info = json["materials"][m]["pbrMetallicRoughness"]["baseColorTexture"];
    const auto& ref = scene.materials[m].base_color_texture;
    EXPECT_EQ(ref.texture, info["index"].get<int>());
    const auto ext = info.value("extensions", nlohmann::json::object()).value("KHR_texture_transform", nlohmann::json::object());
    const auto offset = ext.value("offset", std::vector<float>{0, 0});
    const auto scale = ext.value("scale", std::vector<float>{1, 1});
    EXPECT_NEAR(ref.transform.offset.x, offset[0], kTolerance) << m;
    EXPECT_NEAR(ref.transform.offset.y, offset[1], kTolerance) << m;
    EXPECT_NEAR(ref.transform.rotation, ext.value("rotation", 0.0f), kTolerance) << m;
    EXPECT_NEAR(ref.transform.scale.x, scale[0], kTolerance) << m;
  }
  // Sampler 0 is CLAMP_TO_EDGE with LINEAR filters: no mip selection.
  const auto& sampler = scene.textures.at(0).sampler;
  EXPECT_EQ(sampler.wrap_u, Wrap::ClampToEdge);
  EXPECT_FALSE(sampler.use_mipmaps);
}

TEST(GltfImport, TextureTransformMatrixRotatesCounterClockwise) {
  // Rotating uv (1, 0) by a quarter turn with the extension's matrix gives (0, -1): its rotation
  // block is [cos sin; -sin cos] (KHR_texture_transform README).
  TextureTransform t;
  t.rotation = float(M_PI / 2);
  const glm::vec3 uv = t.matrix() * glm::vec3(1, 0, 1);
  EXPECT_NEAR(uv.x, 0.0f, kTolerance);
  EXPECT_NEAR(uv.y, -1.0f, kTolerance);
}

TEST(GltfImport, CamerasFollowTheJson) {
  ASSERT_EQ(missing_data_message(), "");
  const auto scene = import_gltf(kModelDir / "cameras/Cameras.gltf");
  ASSERT_EQ(scene.cameras.size(), 2u);
  EXPECT_EQ(scene.cameras[0].type, Camera::Type::Perspective);
  EXPECT_NEAR(scene.cameras[0].yfov, 0.7f, kTolerance);
  EXPECT_NEAR(*scene.cameras[0].aspect_ratio, 1.0f, kTolerance);
  EXPECT_EQ(scene.cameras[1].type, Camera::Type::Orthographic);
  EXPECT_NEAR(scene.cameras[1].xmag, 1.0f, kTolerance);
  EXPECT_NEAR(*scene.cameras[1].zfar, 100.0f, kTolerance);
}

// Buffer: positions (0,0,0) (1,0,0) (0,1,0) as floats, then u16 indices 0 1 2 and 2 padding bytes.
constexpr const char* kTriangle =
    R"("buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="}],
       "bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}])";

ImportedScene import_text(const std::string& name, const std::string& body) {
  const auto file = fresh_temp_dir(name) / "scene.gltf";
  write_text(file, std::string(R"({"asset":{"version":"2.0"},)") + kTriangle + "," + body + "}");
  return import_gltf(file);
}

TEST(GltfImport, SparseAccessorReplacesListedElements) {
  // Sparse index 1 (the u16 at byte 2 of view 1) takes the value at byte 24 of view 0: (0,1,0).
  const auto scene = import_text("sparse", R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",
      "sparse":{"count":1,"indices":{"bufferView":1,"byteOffset":2,"componentType":5123},"values":{"bufferView":0,"byteOffset":24}}}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}])");
  const auto& p = scene.meshes.at(0).primitives.at(0);
  ASSERT_EQ(p.positions.size(), 3u);  // no NORMAL: unwelded per triangle, still 3 vertices
  EXPECT_EQ(p.positions[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(p.positions[1], glm::vec3(0, 1, 0));
  EXPECT_EQ(p.positions[2], glm::vec3(0, 1, 0));
}

TEST(GltfImport, WorldTransformsComposeParentThenChild) {
  // Child origin: parent translation (1,2,3) + child translation (1,0,0); the child's scale 2 then
  // doubles its local x axis. The matrix node translates by (0,0,5) (column-major, last column).
  const auto scene = import_text("nodes", R"("nodes":[{"translation":[1,2,3],"children":[1]},{"translation":[1,0,0],"scale":[2,2,2]},
      {"matrix":[1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,5,1]}],"scenes":[{"nodes":[0,2]}],"scene":0)");
  ASSERT_EQ(scene.nodes.size(), 3u);
  EXPECT_EQ(scene.nodes[1].parent, 0);
  EXPECT_EQ(scene.root_nodes, (std::vector<int>{0, 2}));
  const glm::vec4 origin = scene.nodes[1].world * glm::vec4(0, 0, 0, 1);
  const glm::vec4 x_tip = scene.nodes[1].world * glm::vec4(1, 0, 0, 1);
  EXPECT_NEAR(glm::distance(glm::vec3(origin), glm::vec3(2, 2, 3)), 0.0f, kTolerance);
  EXPECT_NEAR(glm::distance(glm::vec3(x_tip), glm::vec3(4, 2, 3)), 0.0f, kTolerance);
  EXPECT_TRUE(scene.nodes[2].has_matrix);
  EXPECT_NEAR(scene.nodes[2].translation.z, 5.0f, kTolerance);
}

TEST(GltfImport, MaterialDefaultsAndEmissiveStrength) {
  const auto scene = import_text("material", R"("materials":[{},{"emissiveFactor":[1,0.5,0],"alphaMode":"MASK","alphaCutoff":0.25,
      "doubleSided":true,"extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":4}}}])");
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_EQ(scene.materials[0].base_color_factor, glm::vec4(1.0f));  // glTF defaults
  EXPECT_EQ(scene.materials[0].metallic_factor, 1.0f);
  EXPECT_EQ(scene.materials[0].alpha_mode, AlphaMode::Opaque);
  EXPECT_EQ(scene.materials[1].emissive_factor, glm::vec3(4.0f, 2.0f, 0.0f));
  EXPECT_EQ(scene.materials[1].alpha_mode, AlphaMode::Mask);
  EXPECT_EQ(scene.materials[1].alpha_cutoff, 0.25f);
  EXPECT_TRUE(scene.materials[1].double_sided);
}

// KHR_lights_punctual keeps its units (lux, candela: the shading model's), converts the cone
// angles from radians, leaves an absent range infinite, and a node places its light.
TEST(GltfImport, PunctualLightsKeepTheExtensionsUnits) {
  const auto scene = import_text("lights", R"("nodes":[{"translation":[0,2,0],"extensions":{"KHR_lights_punctual":{"light":2}}},{}],
      "extensions":{"KHR_lights_punctual":{"lights":[{"type":"directional","color":[0.5,0.6,0.7],"intensity":3},
        {"type":"point","intensity":8,"range":5},{"type":"spot","spot":{"innerConeAngle":0.2,"outerConeAngle":0.6}}]}})");
  ASSERT_EQ(scene.lights.size(), 3u);
  EXPECT_EQ(scene.lights[0].type, LightType::Directional);
  EXPECT_EQ(scene.lights[0].color, glm::vec3(0.5f, 0.6f, 0.7f));
  EXPECT_EQ(scene.lights[0].intensity, 3.0f);
  EXPECT_EQ(scene.lights[1].type, LightType::Point);
  EXPECT_EQ(scene.lights[1].color, glm::vec3(1.0f));  // the extension's default
  EXPECT_EQ(scene.lights[1].intensity, 8.0f);
  EXPECT_EQ(scene.lights[1].range, 5.0f);
  EXPECT_EQ(scene.lights[2].type, LightType::Spot);
  EXPECT_EQ(scene.lights[2].intensity, 1.0f);
  EXPECT_FALSE(scene.lights[2].range.has_value());
  EXPECT_NEAR(scene.lights[2].inner_cone_degrees, 0.2 * 180.0 / 3.14159265358979, 1e-4);
  EXPECT_NEAR(scene.lights[2].outer_cone_degrees, 0.6 * 180.0 / 3.14159265358979, 1e-4);
  ASSERT_EQ(scene.nodes.size(), 2u);
  EXPECT_EQ(scene.nodes[0].light, 2);
  EXPECT_EQ(scene.nodes[1].light, -1);
}

// COLOR_0 as normalized integers, read from the triangle buffer's bytes at offset 12: the float
// 1.0 there is 00 00 80 3F, so unsigned bytes give (0, 0, 128, 63) / 255 and unsigned shorts
// (0, 0x3F80, 0, 0) / 65535 for the first vertex; the second vertex's bytes are all zero.
TEST(GltfImport, VertexColoursDecodeNormalizedIntegers) {
  for (const auto& [component, expected] : {std::pair{5121, glm::vec4(0, 0, 128 / 255.0f, 63 / 255.0f)},
                                            std::pair{5123, glm::vec4(0, 0x3F80 / 65535.0f, 0, 0)}}) {
    const auto scene = import_text("colors", R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"},
        {"bufferView":0,"byteOffset":12,"componentType":)" + std::to_string(component) + R"(,"normalized":true,"count":3,"type":"VEC4"}],
        "meshes":[{"primitives":[{"attributes":{"POSITION":0,"COLOR_0":1}}]}])");
    const auto& colors = scene.meshes.at(0).primitives.at(0).colors;
    ASSERT_EQ(colors.size(), 3u);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(colors[0][k], expected[k], 1e-6f) << component;
    EXPECT_EQ(colors[1], glm::vec4(0.0f));
  }
}

// BoxTexcoords samples one image as base colour (sRGB colour) and as metallic-roughness (linear
// data). Each use must see its own decode: the metallic-roughness levels are box averages of the
// stored bytes themselves (checked here against the file's level 0), the base colour's are averaged
// in linear light, so the two chains differ from level 1 on.
TEST(GltfImport, AnImageUsedAsColourAndAsDataIsDecodedOnceForEach) {
  ASSERT_EQ(missing_data_message(), "");
  const auto scene = import_gltf(kModelDir / "BoxTexcoords-glTF/boxTexcoords.gltf");
  ASSERT_EQ(scene.materials.size(), 1u);
  const Material& m = scene.materials[0];
  const auto image_of = [&](const TextureRef& ref) -> const ImportedImage& {
    return scene.images.at(std::size_t(scene.textures.at(std::size_t(ref.texture)).image));
  };
  const ImportedImage& colour = image_of(m.base_color_texture);
  const ImportedImage& data = image_of(m.metallic_roughness_texture);
  EXPECT_EQ(colour.color_space, ColorSpace::Srgb);
  EXPECT_EQ(data.color_space, ColorSpace::Linear);
  ASSERT_GE(data.mips.size(), 2u);
  EXPECT_EQ(colour.mips[0].rgba8, data.mips[0].rgba8);  // the same stored bytes
  // Level 1 of linear data: each texel the mean of its 2x2 texels at level 0 (even sizes here).
  const MipLevel& l0 = data.mips[0];
  const MipLevel& l1 = data.mips[1];
  ASSERT_EQ(l1.width * 2, l0.width);
  int worst = 0, colour_differs = 0;
  for (int y = 0; y < l1.height; ++y)
    for (int x = 0; x < l1.width; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) sum += l0.rgba8[std::size_t(((2 * y + dy) * l0.width + 2 * x + dx) * 4 + c)];
        const std::size_t at = std::size_t((y * l1.width + x) * 4 + c);
        worst = std::max(worst, std::abs(int(l1.rgba8[at]) - (sum + 2) / 4));
        colour_differs += colour.mips[1].rgba8[at] != l1.rgba8[at];
      }
  EXPECT_LE(worst, 1) << "linear data is averaged as stored";
  EXPECT_GT(colour_differs, 0) << "colour is averaged in linear light";
}

}  // namespace
}  // namespace specula::scene::test
