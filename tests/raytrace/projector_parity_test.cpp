// Projectors (issue 7, docs/projectors.md) on scenes/projector.json: `specula render` against the
// exact per-hit projection of `specula trace` (>= 38 dB PSNR), and the anti-projection counted in
// pixels: the box behind the slide projector is lit with "none" and not with "reject", "frustum" or
// "clamp".
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "cli_support.h"
#include "support/cli.h"

namespace specula::raytrace::test {
namespace {

constexpr double kMinPsnrDb = 38.0;

OIIO::ImageBuf run(const std::string& command, const std::filesystem::path& scene, const std::filesystem::path& out) {
  const test_support::CliResult r =
      test_support::run_specula({command, scene.string(), "-o", out.string(), "--width", "240", "--height", "136"});
  EXPECT_EQ(r.exit_code, 0) << r.output();
  OIIO::ImageBuf image(out.string());
  image.read(0, 0, true, OIIO::TypeDesc::FLOAT);
  return image;
}

double psnr(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
  OIIO::ROI rgb = a.roi();
  rgb.chbegin = 0, rgb.chend = 3;
  const auto cr = OIIO::ImageBufAlgo::compare(a, b, 0.0f, 0.0f, rgb);
  return cr.rms_error > 0 ? 20.0 * std::log10(1.0 / cr.rms_error) : 200.0;
}

// Pixels where `lit` is brighter than `unlit` by more than 4/255 in some channel, in columns
// [x_begin, x_end) (default: all).
int brighter_pixels(const OIIO::ImageBuf& lit, const OIIO::ImageBuf& unlit, int x_begin = 0, int x_end = 1 << 30) {
  int count = 0;
  const OIIO::ROI roi = lit.roi();
  for (int y = roi.ybegin; y < roi.yend; ++y)
    for (int x = std::max(roi.xbegin, x_begin); x < std::min(roi.xend, x_end); ++x) {
      float a[4] = {}, b[4] = {};
      lit.getpixel(x, y, a, 4);
      unlit.getpixel(x, y, b, 4);
      bool brighter = false;
      for (int c = 0; c < 3; ++c) brighter |= a[c] - b[c] > 4.0f / 255.0f;
      count += brighter;
    }
  return count;
}

// The bundled scene with the slide projector's anti-projection mode replaced ("off": without it).
std::filesystem::path with_slide_mode(const std::filesystem::path& scene, const std::string& mode) {
  std::ifstream in(scene);
  nlohmann::json j = nlohmann::json::parse(in);
  nlohmann::json kept = nlohmann::json::array();
  for (auto& e : j["entities"]) {
    if (e["name"] == "slide_projector") {
      if (mode == "off") continue;
      e["projector"]["anti_projection"] = mode;
    }
    kept.push_back(e);
  }
  j["entities"] = kept;
  const auto out = scene.parent_path() / ("projector-" + mode + ".json");
  std::ofstream(out) << j.dump(2);
  return out;
}

TEST(ProjectorParity, RasterMatchesTrace) {
  const auto dir = fresh_directory("projector_parity");
  const auto scene = scene_variant("projector", dir, false);
  const OIIO::ImageBuf raster = run("render", scene, dir / "raster.png");
  const OIIO::ImageBuf traced = run("trace", scene, dir / "traced.png");
  const double db = psnr(raster, traced);
  std::printf("projector parity: PSNR %.2f dB\n", db);
  EXPECT_GE(db, kMinPsnrDb);
}

TEST(ProjectorParity, BehindTheProjectorLitOnlyWithNone) {
  const auto dir = fresh_directory("projector_anti");
  const auto scene = scene_variant("projector", dir, false);
  const OIIO::ImageBuf none = run("render", with_slide_mode(scene, "none"), dir / "none.png");
  const OIIO::ImageBuf reject = run("render", with_slide_mode(scene, "reject"), dir / "reject.png");
  const OIIO::ImageBuf frustum = run("render", with_slide_mode(scene, "frustum"), dir / "frustum.png");
  const OIIO::ImageBuf none_traced = run("trace", with_slide_mode(scene, "none"), dir / "none-traced.png");
  const int lit_none = brighter_pixels(none, reject);
  const int lit_frustum = brighter_pixels(frustum, reject);
  std::printf("pixels lit behind the projector: none %d, frustum %d (against reject)\n", lit_none, lit_frustum);
  EXPECT_GT(lit_none, 200) << "the box behind the projector must show the anti-projection with none";
  EXPECT_EQ(lit_frustum, 0);
  EXPECT_GE(psnr(none, none_traced), kMinPsnrDb) << "the tracer shows the same anti-projection";
  // Inside the closed room the slide (reject) lights only the left wall in front of it, which
  // fills the image's left columns; the right wall, behind the projector, stays as without it.
  const OIIO::ImageBuf off = run("render", with_slide_mode(scene, "off"), dir / "off.png");
  const int front = brighter_pixels(reject, off, 0, 40), elsewhere = brighter_pixels(reject, off, 60);
  const int behind_none = brighter_pixels(none, off, 120);
  std::printf("slide (reject) lit pixels: %d in columns < 40, %d elsewhere; none: %d in columns >= 120\n", front,
              elsewhere, behind_none);
  EXPECT_GT(front, 500);
  EXPECT_EQ(elsewhere, 0);
  EXPECT_GT(behind_none, 1000) << "with none the wall behind the projector gets the mirrored image";
}

// clamp (q = max(q, epsilon) before the divide): a point behind the projector lands far outside
// [0, 1]^2 and gets the black border, so clamp lights exactly what reject lights; the tracer agrees.
TEST(ProjectorParity, ClampLightsWhatRejectLightsAndMatchesTheTracer) {
  const auto dir = fresh_directory("projector_clamp");
  const auto scene = scene_variant("projector", dir, false);
  const OIIO::ImageBuf clamp = run("render", with_slide_mode(scene, "clamp"), dir / "clamp.png");
  const OIIO::ImageBuf reject = run("render", with_slide_mode(scene, "reject"), dir / "reject.png");
  const OIIO::ImageBuf none = run("render", with_slide_mode(scene, "none"), dir / "none.png");
  const OIIO::ImageBuf clamp_traced = run("trace", with_slide_mode(scene, "clamp"), dir / "clamp-traced.png");
  const int brighter_than_reject = brighter_pixels(clamp, reject), darker_than_reject = brighter_pixels(reject, clamp);
  const int darker_than_none = brighter_pixels(none, clamp);
  std::printf("clamp against reject: %d brighter, %d darker; against none: %d darker\n", brighter_than_reject,
              darker_than_reject, darker_than_none);
  EXPECT_EQ(brighter_than_reject, 0);
  EXPECT_EQ(darker_than_reject, 0);
  EXPECT_GT(darker_than_none, 200) << "none's anti-projection must be gone";
  EXPECT_GE(psnr(clamp, clamp_traced), kMinPsnrDb);
}

}  // namespace
}  // namespace specula::raytrace::test
