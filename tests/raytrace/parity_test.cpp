// Parity, the reason the ground truth can be trusted: on scenes with no mirrors, `specula render`
// (rasterizer, lavapipe) and `specula trace` (Embree) of the same frame agree to >= 40 dB PSNR
// (OpenImageIO's comparison), and away from silhouettes and texture edges no pixel differs by more
// than kMaxInteriorDifference. Then every difference measured later belongs to a reflection method.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_support.h"
#include "support/cli.h"

namespace specula::raytrace::test {
namespace {

constexpr double kMinPsnrDb = 40.0;
// Away from edges both sides interpolate the same attributes and sample the same mips; what is
// left is rasterizer float precision and texture filtering precision (8 sub-texel bits on
// lavapipe): 3/255 of the 8-bit output.
constexpr float kMaxInteriorDifference = 3.0f / 255.0f;
// A pixel is an edge pixel when its 3x3 neighbourhood in either image spans more than this.
constexpr float kEdgeContrast = 0.04f;

struct Comparison {
  double psnr_db = 0;
  double mean = 0;  // mean RGB of the traced image: an all-black pair would agree perfectly
  float max_interior_difference = 0;
  int interior_pixels = 0;
};

Comparison compare_renders(const std::filesystem::path& scene, const std::filesystem::path& dir, int frame) {
  const auto raster = dir / "raster.png", traced = dir / "traced.png";
  const std::vector<std::string> size = {"--width", "240", "--height", "136", "--frame", std::to_string(frame)};
  std::vector<std::string> render_args = {"render", scene.string(), "-o", raster.string()};
  std::vector<std::string> trace_args = {"trace", scene.string(), "-o", traced.string()};
  render_args.insert(render_args.end(), size.begin(), size.end());
  trace_args.insert(trace_args.end(), size.begin(), size.end());
  const test_support::CliResult r = test_support::run_specula(render_args), t = test_support::run_specula(trace_args);
  EXPECT_EQ(r.exit_code, 0) << r.output();
  EXPECT_EQ(t.exit_code, 0) << t.output();
  OIIO::ImageBuf a(raster.string()), b(traced.string());
  a.read(0, 0, true, OIIO::TypeDesc::FLOAT);
  b.read(0, 0, true, OIIO::TypeDesc::FLOAT);
  OIIO::ROI rgb = a.roi();
  rgb.chbegin = 0, rgb.chend = 3;  // colour only: the two writers need not agree on alpha
  const OIIO::ImageBufAlgo::CompareResults cr = OIIO::ImageBufAlgo::compare(a, b, 0.0f, 0.0f, rgb);
  Comparison c;
  c.psnr_db = cr.rms_error > 0 ? 20.0 * std::log10(1.0 / cr.rms_error) : 200.0;
  const OIIO::ImageBufAlgo::PixelStats traced_stats = OIIO::ImageBufAlgo::computePixelStats(b);
  c.mean = (traced_stats.avg[0] + traced_stats.avg[1] + traced_stats.avg[2]) / 3.0;
  const OIIO::ROI roi = a.roi();
  auto value = [](const OIIO::ImageBuf& im, int x, int y, int ch) {
    float v[4] = {};
    im.getpixel(x, y, v, 4);
    return v[ch];
  };
  for (int y = roi.ybegin + 1; y < roi.yend - 1; ++y)
    for (int x = roi.xbegin + 1; x < roi.xend - 1; ++x) {
      bool edge = false;
      for (int ch = 0; ch < 3 && !edge; ++ch)
        for (const OIIO::ImageBuf* im : {&a, &b}) {
          float lo = 1e9f, hi = -1e9f;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const float v = value(*im, x + dx, y + dy, ch);
              lo = std::min(lo, v), hi = std::max(hi, v);
            }
          if (hi - lo > kEdgeContrast) edge = true;
        }
      if (edge) continue;
      ++c.interior_pixels;
      for (int ch = 0; ch < 3; ++ch)
        c.max_interior_difference = std::max(c.max_interior_difference, std::abs(value(a, x, y, ch) - value(b, x, y, ch)));
    }
  std::printf("parity: PSNR %.2f dB, max interior difference %.4f (%.1f/255) over %d interior pixels\n", c.psnr_db,
              c.max_interior_difference, c.max_interior_difference * 255.0f, c.interior_pixels);
  return c;
}

TEST(RaytraceParity, CornellMirrorWithTheMirrorMadeDiffuse) {
  const auto dir = fresh_directory("parity_cornell");
  const auto scene = scene_variant("cornell-mirror", dir, /*diffuse=*/true);
  for (int frame : {0, 17}) {  // the box moves between them
    const Comparison c = compare_renders(scene, dir, frame);
    EXPECT_GE(c.psnr_db, kMinPsnrDb) << "frame " << frame;
    EXPECT_GT(c.interior_pixels, 240 * 136 / 3) << "the edge mask must leave most of the image";
    EXPECT_LE(c.max_interior_difference, kMaxInteriorDifference) << "frame " << frame;
  }
}

TEST(RaytraceParity, TexturedGltfScene) {
  const std::filesystem::path box = "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf";
  ASSERT_TRUE(std::filesystem::exists(box)) << "needs Debian's assimp-testmodels (bash tools/setup.sh test installs it)";
  const auto dir = fresh_directory("parity_textured");
  const auto scene = dir / "textured.json";
  std::ofstream(scene) << R"({
  "version": 1,
  "assets": {"gltf": {"box": ")" << box.string() << R"("}},
  "settings": {"ambient": [0.05, 0.05, 0.05], "camera": "camera"},
  "entities": [
    {"name": "box", "transform": {"rotation": [0.2, 0.35, 0.05, 0.9137833], "scale": 1.2}, "mesh": {"asset": "box"}},
    {"name": "camera", "transform": {"translation": [0, 0, 3.2]}, "camera": {"fov_y_degrees": 50, "near": 0.1, "far": 20}},
    {"name": "sun", "transform": {"rotation": [-0.3, 0.2, 0, 0.9327379]}, "light": {"type": "directional", "intensity": 2.5}},
    {"name": "lamp", "transform": {"translation": [1.5, 1.5, 2]}, "light": {"type": "point", "intensity": 3, "range": 10}}
  ]
})";
  const Comparison c = compare_renders(scene, dir, 0);
  EXPECT_GE(c.psnr_db, kMinPsnrDb);
  EXPECT_GT(c.interior_pixels, 1000);
  EXPECT_LE(c.max_interior_difference, kMaxInteriorDifference);
}

// glTF's face culling (frame/face_culling.h) in both renderers: the bundled room's walls are
// single-sided and face inward, so from outside the near walls are culled and the far walls' insides
// show through; a mirrored instance (negative determinant) reverses which winding faces front; a
// double-sided copy of the room shows its walls from behind, lit with the normal reversed. A
// rasterizer that culls nothing shows the outside of the near walls instead and fails the first
// test far below its bound.
std::filesystem::path room_scene(const std::filesystem::path& dir, const std::string& name, const std::string& camera,
                                 const std::string& room_scale, bool double_sided) {
  const std::filesystem::path assets = std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes/assets";
  std::filesystem::path room = assets / "room.gltf";
  if (double_sided) {  // a copy of the room asset beside the scene, every material double-sided
    nlohmann::json gltf = nlohmann::json::parse(std::ifstream(room));
    for (auto& material : gltf["materials"]) material["doubleSided"] = true;
    for (const char* file : {"room.bin", "checker.png"})
      std::filesystem::copy_file(assets / file, dir / file, std::filesystem::copy_options::overwrite_existing);
    room = dir / "room-double-sided.gltf";
    std::ofstream(room) << gltf.dump();
  }
  const auto scene = dir / (name + ".json");
  std::ofstream(scene) << R"({
  "version": 1,
  "assets": {"gltf": {"room": ")" << room.string() << R"(", "box": ")" << (assets / "box.gltf").string() << R"("}},
  "settings": {"ambient": [0.05, 0.05, 0.05], "camera": "camera"},
  "entities": [
    {"name": "room", "transform": {"scale": )" << room_scale << R"(}, "mesh": {"asset": "room"}},
    {"name": "mirrored_box", "transform": {"translation": [0.7, 0.4, 0.2], "rotation": [0, 0.38268343, 0, 0.9238795],
                                           "scale": [-0.4, 0.4, 0.4]}, "mesh": {"asset": "box"}},
    {"name": "camera", "transform": )" << camera << R"(, "camera": {"fov_y_degrees": 60, "near": 0.05, "far": 50}},
    {"name": "inside_lamp", "transform": {"translation": [0.3, 2.5, 0.4]}, "light": {"type": "point", "intensity": 4, "range": 8}},
    {"name": "outside_lamp", "transform": {"translation": [2, 4, 7]}, "light": {"type": "point", "intensity": 30, "range": 20}}
  ]
})";
  return scene;
}

constexpr const char* kOutside = R"({"translation": [1.5, 2.2, 6.5], "rotation": [-0.08, 0.1, 0, 0.9917]})";
constexpr const char* kInside = R"({"translation": [0.2, 1.4, 1.7], "rotation": [-0.08, 0.05, 0, 0.9955]})";

void expect_parity(const std::filesystem::path& scene, const std::filesystem::path& dir) {
  const Comparison c = compare_renders(scene, dir, 0);
  EXPECT_GT(c.mean, 0.05) << "the room must be in view and lit";
  EXPECT_GE(c.psnr_db, kMinPsnrDb);
  EXPECT_GT(c.interior_pixels, 240 * 136 / 3);
  EXPECT_LE(c.max_interior_difference, kMaxInteriorDifference);
}

TEST(RaytraceParity, ClosedRoomSeenFromOutsideCullsItsNearWalls) {
  const auto dir = fresh_directory("parity_room_outside");
  expect_parity(room_scene(dir, "outside", kOutside, "1", false), dir);
}

TEST(RaytraceParity, MirroredClosedRoomSeenFromInsideKeepsItsWalls) {
  const auto dir = fresh_directory("parity_room_inside");
  expect_parity(room_scene(dir, "inside", kInside, "[-1, 1, 1]", false), dir);
}

TEST(RaytraceParity, DoubleSidedClosedRoomSeenFromOutsideShowsItsWalls) {
  const auto dir = fresh_directory("parity_room_double_sided");
  expect_parity(room_scene(dir, "outside", kOutside, "1", true), dir);
}

}  // namespace
}  // namespace specula::raytrace::test
