// The panel's probe controls as `--input` scripts drive them, under Xvfb with lavapipe and the
// validation layer (view_support.h). Each edit is checked against an independent path: the
// screenshot equals `specula render` of a scene file written with that setting (the render path
// from a file, the viewer's overrides not involved); the box overlay is found at the box edges
// projected here by hand from the scene's camera, and nowhere else; the cube-faces view matches
// the probe baked by Embree (`specula bake`).
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>

#include <glm/glm.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "support/cli.h"
#include "support/files.h"
#include "view_support.h"

namespace {

namespace fs = std::filesystem;
using namespace specula::test_support;

const std::string kDemo = std::string(SPECULA_SOURCE_DIR) + "/scenes/demo.json";
const std::string kCornell = std::string(SPECULA_SOURCE_DIR) + "/scenes/cornell-mirror.json";

class ViewProbes : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0)
      GTEST_SKIP() << "xvfb-run is not installed (Debian xvfb; tools/setup.sh installs it)";
  }
};

fs::path render(const fs::path& scene, const std::string& name, const std::string& frame = "4") {
  const fs::path out = view_scratch(name);
  const std::vector<std::string> args = {"render", scene.string(), "--width", "320", "--height", "180", "--frame", frame,
                                         "-o", out.string()};
  const CliResult r = run_specula(args);
  EXPECT_EQ(r.exit_code, 0) << r.output();
  return out;
}

// The scripted frames 0..4 of `scene` with `events`, the last one saved (panel hidden).
fs::path view(const fs::path& scene, const std::string& name, const std::string& events,
              const std::vector<std::string>& extra = {}) {
  const fs::path shot = view_scratch(name + ".png");
  fs::remove(shot);
  std::vector<std::string> args = {scene.string(), "--width", "320", "--height", "180", "--frames", "5", "--input",
                                   write_events(name + ".events", events).string(), "--screenshot", shot.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const ViewResult v = run_view(args, name);
  EXPECT_EQ(v.exit_code, 0) << v.err;
  return shot;
}

// mapping octahedral, size 64 and parallax off, edited in the viewer, draw what the scene file
// saying so draws, and still do after a reload (R); the edit changes the picture (the file's own
// settings draw another one).
TEST_F(ViewProbes, ScriptedEditEqualsRenderOfTheFileWithThatSetting) {
  const fs::path shot = view(kCornell, "edit-octahedral",
                             "0 probe-set 0 mapping octahedral\n1 probe-set 0 size 64\n2 probe-set 0 parallax off\n"
                             "3 key R\n");
  EXPECT_NE(read_text(view_scratch("edit-octahedral.stderr")).find("view: reloaded"), std::string::npos);
  const fs::path edited = copy_scene(kCornell, "cornell-octahedral.json",
                                     {{"\"mapping\": \"cube\", \"size\": 128", "\"mapping\": \"octahedral\", \"size\": 64"},
                                      {"\"box_parallax\": true", "\"box_parallax\": false"}});
  const Pixels viewed = read_png(shot), reference = read_png(render(edited, "cornell-octahedral-4.png"));
  const Pixels unedited = read_png(render(kCornell, "cornell-4.png"));
  ASSERT_EQ(viewed.width, 320);
  ASSERT_EQ(reference.width, 320);
  EXPECT_LE(max_difference(viewed, reference), 1);
  EXPECT_GT(max_difference(unedited, reference), 16);
}

// A cube face of an EXR baked by `specula bake` as the viewer shows it: sRGB bytes, clamped.
Pixels baked_face(const fs::path& exr, int face) {
  OIIO::ImageBuf buf(exr.string(), face, 0);
  Pixels p;
  if (!buf.read(face, 0, true, OIIO::TypeDesc::FLOAT)) return p;
  p.width = buf.spec().width;
  p.height = buf.spec().height;
  std::vector<float> rgb(size_t(p.width) * p.height * 3);
  buf.get_pixels(OIIO::ROI(0, p.width, 0, p.height, 0, 1, 0, 3), OIIO::TypeDesc::FLOAT, rgb.data());
  p.rgba.assign(size_t(p.width) * p.height * 4, 255);
  for (size_t i = 0; i < size_t(p.width) * p.height; ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = std::clamp(rgb[i * 3 + c], 0.0f, 1.0f);
      const float e = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;  // sRGB, by its formula
      p.rgba[i * 4 + c] = uint8_t(e * 255.0f + 0.5f);
    }
  return p;
}

// PSNR in dB of the RGB of face `face` of the strip against `ref`.
double face_psnr(const Pixels& strip, int face, const Pixels& ref) {
  double sum = 0.0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const double d = double(strip.at(face * ref.width + x, y)[c]) - double(ref.at(x, y)[c]);
        sum += d * d;
      }
  const double mse = sum / (double(ref.width) * ref.height * 3);
  return 10.0 * std::log10(255.0 * 255.0 / std::max(mse, 1e-12));
}

// The largest difference of any RGB channel between face `face` of the strip and `ref`, in 1/255 steps.
int face_difference(const Pixels& strip, int face, const Pixels& ref) {
  int worst = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(strip.at(face * ref.width + x, y)[c]) - int(ref.at(x, y)[c])));
  return worst;
}

fs::path bake_cube(const std::string& scene, const std::string& probe, int size, const std::string& name) {
  const fs::path baked = view_scratch(name);
  const CliResult b = run_specula({"bake", scene, "--probe", probe, "--mapping", "cube", "--size", std::to_string(size),
                                   "--frame", "0", "-o", baked.string()});
  EXPECT_EQ(b.exit_code, 0) << b.output();
  return baked;
}

// "render": "traced" in the viewer is traced as `specula render` traces it, not rasterized: the
// screenshot equals render of the file saying "traced", and the probe's faces are the ones
// `specula bake` traces (a rasterized cube differs from them by up to 56/255 here).
TEST_F(ViewProbes, TracedProbeIsTracedAsRenderTracesIt) {
  const fs::path strip_png = view_scratch("traced-faces.png");
  fs::remove(strip_png);
  const fs::path shot = view(kCornell, "edit-traced", "0 key Space\n0 probe-set 0 size 64\n0 probe-set 0 render traced\n"
                                                      "3 save-faces " + strip_png.string() + "\n");
  const fs::path traced = copy_scene(kCornell, "cornell-traced.json",
                                     {{"\"size\": 128", "\"size\": 64, \"render\": \"traced\""}});
  EXPECT_LE(max_difference(read_png(shot), read_png(render(traced, "cornell-traced-0.png", "0"))), 1);
  const fs::path baked = bake_cube(kCornell, "room_probe", 64, "traced-bake.exr");
  const Pixels strip = read_png(strip_png);
  ASSERT_EQ(strip.width, 6 * 64);
  for (int face = 0; face < 6; ++face) EXPECT_LE(face_difference(strip, face, baked_face(baked, face)), 1) << "face " << face;
}

// The reason printed after "budget B dB: " up to the source in brackets.
std::string reason_in(const std::string& text, const std::string& budget) {
  const size_t start = text.find(budget);
  if (start == std::string::npos) return "(no choice printed)";
  const size_t end = text.find(" (", start + budget.size());
  return text.substr(start + budget.size(), end - start - budget.size());
}

// A budget set in the viewer is chosen for as `specula render` chooses it for the file with that
// budget: the same measurements, keyed alike (render finds the viewer's in the cache), the same
// choice and reason, and the same picture, which is not the file's own 128 cube.
TEST_F(ViewProbes, BudgetEditIsChosenAsRenderChoosesIt) {
  const fs::path cache = view_scratch("calibration-cache");
  fs::remove_all(cache);
  // Both files in one folder with the same assets: the measurements' key is the scene's content.
  const fs::path plain = copy_scene(kCornell, "cornell-plain.json");
  const fs::path shot = view_scratch("edit-budget.png");
  const std::vector<std::string> budget_options = {"--calibration-cache", cache.string(), "--calibration-sizes", "16,128"};
  std::vector<std::string> args = {plain.string(), "--width", "320", "--height", "180", "--frame", "4", "--frames", "1",
                                   "--input", write_events("budget.events", "0 probe-set 0 size auto\n0 probe-set 0 psnr_db 15\n").string(),
                                   "--screenshot", shot.string()};
  args.insert(args.end(), budget_options.begin(), budget_options.end());
  const ViewResult v = run_view(args, "budget");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.err.find("(calibrated)"), std::string::npos) << v.err;
  const fs::path budgeted = copy_scene(kCornell, "cornell-budget.json",
                                       {{"\"size\": 128", "\"size\": \"auto\", \"quality\": {\"psnr_db\": 15}"}});
  const fs::path ref = view_scratch("cornell-budget-4.png");
  std::vector<std::string> render_args = {"render", budgeted.string(), "--width", "320", "--height", "180", "--frame", "4",
                                          "-o", ref.string()};
  render_args.insert(render_args.end(), budget_options.begin(), budget_options.end());
  const CliResult r = run_specula(render_args);
  ASSERT_EQ(r.exit_code, 0) << r.output();
  EXPECT_NE(r.out.find("(cache, "), std::string::npos) << r.out;
  const std::string budget = "probe 'room_probe': budget 15 dB: ";
  EXPECT_EQ(reason_in(v.err, budget), reason_in(r.out, budget));
  EXPECT_LE(max_difference(read_png(shot), read_png(ref)), 1);
  EXPECT_GT(max_difference(read_png(ref), read_png(render(kCornell, "cornell-budget-unedited-4.png"))), 8);
}

TEST_F(ViewProbes, BadProbeSettingNamesFileLineAndColumn) {
  const fs::path events = write_events("bad-probe.events", "0 probe-set 0 size 64\n1 probe-set 0 mapping sideways\n");
  const ViewResult v = run_view({kDemo, "--width", "64", "--height", "36", "--frames", "3", "--input", events.string()},
                                "bad-probe");
  EXPECT_EQ(v.exit_code, 2);
  EXPECT_NE(v.err.find(events.string() + ":2:23: mapping takes auto or "), std::string::npos) << v.err;
  const fs::path direct = write_events("bad-direct.events", "0 probe-set 0 render direct\n");
  const ViewResult d = run_view({kDemo, "--width", "64", "--height", "36", "--frames", "2", "--input", direct.string()},
                                "bad-direct");
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_NE(d.err.find(direct.string() + ":1:22: probe 'sphere_probe': render direct applies to dual-paraboloid"),
            std::string::npos) << d.err;
}

// The demo's camera (scenes/demo.json): at (0, 1.5, 3.6), turned 20 degrees down about x, a
// 50 degree vertical field of view. World point -> pixel, by hand (no engine matrix).
glm::vec2 demo_pixel(const glm::vec3& p, int width, int height) {
  const glm::vec3 d = p - glm::vec3(0.0f, 1.5f, 3.6f);
  const float a = glm::radians(20.0f);  // undoing the camera's -20 degree pitch
  const glm::vec3 c(d.x, d.y * std::cos(a) - d.z * std::sin(a), d.y * std::sin(a) + d.z * std::cos(a));
  const float t = std::tan(glm::radians(25.0f)), aspect = float(width) / float(height);
  const float x = c.x / (-c.z) / (t * aspect), y = c.y / (-c.z) / t;
  return {(x + 1.0f) * 0.5f * float(width), (1.0f - y) * 0.5f * float(height)};
}

float distance_to_segment(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b) {
  const glm::vec2 ab = b - a;
  const float t = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

// With "boxes show" the selected probe's parallax and influence boxes are drawn: every pixel on
// their projected edges changes, every pixel more than 4 pixels from all edges stays as it was.
TEST_F(ViewProbes, BoxOverlayDrawsTheProjectedBoxEdgesOnly) {
  const glm::vec3 boxes[2][2] = {{{-1.3f, 0.0f, -1.0f}, {-0.1f, 1.3f, 0.6f}}, {{-2.0f, -0.1f, -1.8f}, {1.6f, 2.2f, 1.4f}}};
  const fs::path scene = copy_scene(
      kDemo, "demo-boxes.json",
      {{"\"update\": \"every_frame\"}", "\"update\": \"every_frame\", \"parallax_box\": {\"min\": [-1.3, 0, -1], \"max\": "
                                        "[-0.1, 1.3, 0.6]}, \"influence_box\": {\"min\": [-2, -0.1, -1.8], \"max\": [1.6, 2.2, 1.4]}}"}});
  const fs::path with = view_scratch("boxes-on.png"), without = view_scratch("boxes-off.png");
  const fs::path events = write_events("boxes.events", "0 key Space\n2 boxes show\n2 screenshot " + with.string() +
                                                           "\n3 boxes hide\n3 screenshot " + without.string() + "\n");
  const int w = 320, h = 180;
  const ViewResult v = run_view({scene.string(), "--width", std::to_string(w), "--height", std::to_string(h), "--frames",
                                 "5", "--no-panel", "--input", events.string()}, "boxes");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const Pixels on = read_png(with), off = read_png(without);
  ASSERT_EQ(on.width, w);
  ASSERT_EQ(off.width, w);
  std::vector<std::pair<glm::vec2, glm::vec2>> edges;
  for (const auto& box : boxes)
    for (int i = 0; i < 8; ++i)
      for (int axis = 1; axis < 8; axis <<= 1) {
        if (i & axis) continue;
        const auto corner = [&](int k) {
          return glm::vec3(k & 1 ? box[1].x : box[0].x, k & 2 ? box[1].y : box[0].y, k & 4 ? box[1].z : box[0].z);
        };
        edges.push_back({demo_pixel(corner(i), w, h), demo_pixel(corner(i | axis), w, h)});
      }
  const auto differs_near = [&](int x, int y) {  // the 3x3 pixels around (x, y)
    int worst = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(on.at(x + dx, y + dy)[c]) - int(off.at(x + dx, y + dy)[c])));
    return worst;
  };
  int sampled = 0, changed = 0;
  for (const auto& [a, b] : edges)
    for (int k = 1; k < 20; ++k) {
      const glm::vec2 p = a + (b - a) * (float(k) / 20.0f);
      const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
      if (x < 2 || y < 2 || x >= w - 2 || y >= h - 2) continue;
      ++sampled;
      if (differs_near(x, y) > 24) ++changed;
    }
  EXPECT_GT(sampled, 200);
  EXPECT_GE(changed, sampled * 98 / 100) << changed << " of " << sampled << " edge samples changed";
  int far_changed = 0, far = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
      bool near = false;
      for (const auto& [a, b] : edges) near = near || distance_to_segment(p, a, b) <= 4.0f;
      if (near) continue;
      ++far;
      for (int c = 0; c < 4; ++c)
        if (on.at(x, y)[c] != off.at(x, y)[c]) {
          ++far_changed;
          break;
        }
    }
  EXPECT_GT(far, w * h / 2);
  EXPECT_EQ(far_changed, 0);
}

// The cube-faces view of the selected probe (saved as the panel shows it) is the probe as Embree
// bakes it, face by face in the cube's layer order: each face agrees with its own baked face far
// better than with any other.
TEST_F(ViewProbes, CubeFacesViewMatchesTheBakedProbe) {
  const fs::path strip_png = view_scratch("faces.png");
  fs::remove(strip_png);
  const fs::path events = write_events("faces.events", "0 key Space\n0 probe-set 0 size 64\n0 probe 0\n0 faces show\n"
                                                           "3 save-faces " + strip_png.string() + "\n");
  const ViewResult v = run_view({kDemo, "--width", "320", "--height", "180", "--frames", "4", "--input", events.string()},
                                "faces");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const fs::path baked = bake_cube(kDemo, "sphere_probe", 64, "faces-bake.exr");
  const Pixels strip = read_png(strip_png);
  ASSERT_EQ(strip.width, 6 * 64);
  ASSERT_EQ(strip.height, 64);
  for (int face = 0; face < 6; ++face) {
    const Pixels ref = baked_face(baked, face);
    ASSERT_EQ(ref.width, 64);
    const double own = face_psnr(strip, face, ref);
    EXPECT_GT(own, 28.0) << "face " << face;
    std::printf("face %d: %.1f dB against its baked face\n", face, own);
    for (int other = 0; other < 6; ++other)
      if (other != face) {
        EXPECT_GT(own, face_psnr(strip, other, ref) + 6.0) << "face " << face << " against " << other;
      }
  }
}

}  // namespace
