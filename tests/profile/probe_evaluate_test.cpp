// `specula evaluate` end to end on scenes/cornell-mirror.json: the frame error is measured
// against Embree's reference (specula trace) and the map error against Embree's bake, both
// independent of the rasterizer. Small images and sizes keep each run to a few seconds.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "support/cli.h"
#include "support/files.h"

namespace {

using specula::test_support::run_specula;

struct Result {
  double psnr_db = 0, map_psnr_db = 0, psnr_aa_db = 0;
};

// Runs evaluate and returns its results by "method size parallax".
std::map<std::string, Result> evaluate(const std::string& name, const std::vector<std::string>& args,
                                       const std::string& scene = "scenes/cornell-mirror.json") {
  // Under this build tree, not /tmp: another checkout's ctest may run the same test at once.
  const std::filesystem::path dir = std::filesystem::path(SPECULA_BINARY_DIR) / "tests/profile/scratch" / ("evaluate-" + name);
  std::filesystem::remove_all(dir);
  std::vector<std::string> command = {"evaluate", fmt::format("{}/{}", SPECULA_SOURCE_DIR, scene), "-o", dir.string(),
                                      "--width", "160", "--height", "90"};
  command.insert(command.end(), args.begin(), args.end());
  const auto r = run_specula(command);
  EXPECT_EQ(r.exit_code, 0) << r.output();
  std::map<std::string, Result> out;
  std::ifstream in(dir / "results.json");
  if (!in) {
    ADD_FAILURE() << "no results.json in " << dir;
    return out;
  }
  for (const nlohmann::json& j : nlohmann::json::parse(in))
    out[fmt::format("{} {} {}", j["mapping"].get<std::string>(), j["size"].get<int>(), j["parallax"].get<bool>() ? "on" : "off")] =
        {j["psnr_db"].get<double>(), j["map_psnr_db"].get<double>(), j["psnr_aa_db"].get<double>()};
  EXPECT_TRUE(std::filesystem::exists(dir / "results.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "tradeoff.png"));
  std::filesystem::remove_all(dir);
  return out;
}

TEST(ProbeEvaluate, BoxParallaxRaisesTheCubeProbesPsnr) {
  const auto r = evaluate("parallax", {"--methods", "cube", "--sizes", "256", "--parallax", "both"});
  ASSERT_EQ(r.size(), 2u);
  // The mirror sphere sits 0.6-1.4 m from the walls its probe sees: without correction the
  // reflection of every wall is displaced. Measured 22.3 dB without, 26.1 dB with (320x180).
  EXPECT_GT(r.at("cube 256 on").psnr_db, r.at("cube 256 off").psnr_db + 1.5);
}

// Both references are Embree's: one ray through each pixel centre, and 16 jittered rays averaged
// over the pixel. A multisampled frame integrates the pixel as the second does.
TEST(ProbeEvaluate, MultisampledFramesAreCloserToTheAntialiasedReference) {
  const std::vector<std::string> method = {"--methods", "cube", "--sizes", "128", "--parallax", "on"};
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), method.begin(), method.end());
    return extra;
  };
  const Result one = evaluate("msaa1", with({"--msaa", "1"})).at("cube 128 on");
  const Result four = evaluate("msaa4", with({"--msaa", "4"})).at("cube 128 on");
  const Result same = evaluate("spp1", with({"--reference-spp", "1"})).at("cube 128 on");
  std::printf("cube 128 parallax, centre-ray / antialiased reference: msaa 1 %.2f / %.2f dB, msaa 4 %.2f / %.2f dB\n",
              one.psnr_db, one.psnr_aa_db, four.psnr_db, four.psnr_aa_db);
  EXPECT_GT(four.psnr_aa_db, one.psnr_aa_db + 0.5);
  // The mip-filtered lookup inside the mirror is closer to the pixel's average than to one ray
  // through its centre, with one sample or four.
  EXPECT_GT(one.psnr_aa_db, one.psnr_db + 2.0);
  EXPECT_GT(four.psnr_aa_db, four.psnr_db + 2.0);
  // With one ray per pixel the antialiased reference is the centre-ray one.
  EXPECT_EQ(same.psnr_aa_db, same.psnr_db);
  EXPECT_EQ(same.psnr_db, one.psnr_db);
}

TEST(ProbeEvaluate, HemisphericalAfterACameraTurnIsWorseThanSpherical) {
  const auto turned =
      evaluate("turned", {"--methods", "hemispherical,spherical", "--sizes", "128", "--parallax", "off", "--turn", "25"});
  const auto straight =
      evaluate("straight", {"--methods", "hemispherical", "--sizes", "128", "--parallax", "off", "--turn", "0"});
  ASSERT_EQ(turned.size(), 2u);
  // The viewer-at-infinity lookup is wrong for every pixel a camera sees at an angle.
  EXPECT_LT(turned.at("hemispherical 128 off").psnr_db, turned.at("spherical 128 off").psnr_db - 1.0);
  // The map itself is rebuilt for the turned view: against a bake in the new eye frame it is as
  // good as the unturned map against the unturned bake.
  EXPECT_NEAR(turned.at("hemispherical 128 off").map_psnr_db, straight.at("hemispherical 128 off").map_psnr_db, 1.0);
}

// The documented bounds (docs/probes.md, "Map error against the bake"): the lowest PSNR each
// method may reach against the bake on cornell-mirror, at sizes 64 and 128.
const std::map<std::string, std::pair<double, double>> kMapPsnrBound = {
    {"cylindrical", {26.5, 30.0}},     {"hemispherical", {25.0, 28.0}}, {"spherical", {25.0, 28.0}},
    {"cube", {52.0, 55.5}},            {"dual-paraboloid", {27.5, 30.0}}, {"equirect", {27.0, 31.5}},
    {"octahedral", {25.5, 29.0}},      {"dual-paraboloid-direct", {13.0, 13.0}},
    // Traced maps are the bake itself, so this bounds what the upload and read-back keep: the
    // layers in order, rows the right way up, RGBA16F rounding (about 80 dB).
    {"cube-traced", {70.0, 70.0}},     {"octahedral-traced", {70.0, 70.0}}};

TEST(ProbeEvaluate, EachMethodsMapErrorStaysWithinItsDocumentedBound) {
  const auto r = evaluate("bounds", {"--sizes", "64,128", "--parallax", "off"});
  ASSERT_EQ(r.size(), 2 * kMapPsnrBound.size());
  for (const auto& [method, bound] : kMapPsnrBound) {
    EXPECT_GE(r.at(method + " 64 off").map_psnr_db, bound.first) << method;
    EXPECT_GE(r.at(method + " 128 off").map_psnr_db, bound.second) << method;
    // Conversion from the cube converges with size; the direct warp is limited by the room's
    // 18 triangles instead (next test).
    if (method != "dual-paraboloid-direct" && !method.ends_with("-traced")) {
      EXPECT_GT(r.at(method + " 128 off").map_psnr_db, r.at(method + " 64 off").map_psnr_db + 1.0) << method;
    }
  }
}

TEST(ProbeEvaluate, DirectDualParaboloidErrorIsTheMeshTessellation) {
  // The same room with every wall quad split 16 x 16: the warped straight edges approach the
  // true curved images of the walls, and the map error falls to that of conversion.
  const std::vector<std::string> args = {"--methods", "dual-paraboloid-direct,dual-paraboloid", "--sizes", "128",
                                         "--parallax", "off"};
  const auto coarse = evaluate("dp-coarse", args);
  const auto fine = evaluate("dp-fine", args, "scenes/cornell-mirror-fine.json");
  const double coarse_direct = coarse.at("dual-paraboloid-direct 128 off").map_psnr_db;
  const double fine_direct = fine.at("dual-paraboloid-direct 128 off").map_psnr_db;
  EXPECT_GT(fine_direct, coarse_direct + 10.0);
  EXPECT_GT(fine_direct, fine.at("dual-paraboloid 128 off").map_psnr_db - 2.0);
}

TEST(ProbeEvaluate, DirectDualParaboloidWithItsBoundCheckedStaysWithinTheConvertedBound) {
  // What the renderer does by default (dual-paraboloid-auto): on both rooms the direct warp's error
  // bound at size 128 exceeds half a texel (docs/probes.md, "The direct warp's error bound"), so
  // the probe is converted from the cube, and its map error is held to the converted method's bound.
  const std::vector<std::string> args = {"--methods", "dual-paraboloid-auto", "--sizes", "128", "--parallax", "off"};
  for (const char* scene : {"scenes/cornell-mirror.json", "scenes/cornell-mirror-fine.json"}) {
    const auto r = evaluate("dp-auto", args, scene);
    EXPECT_GE(r.at("dual-paraboloid-auto 128 off").map_psnr_db, kMapPsnrBound.at("dual-paraboloid").second) << scene;
  }
}

// cornell-mirror with every room material double-sided (as most glTF sample models are): a cube
// face is a mirror image of a camera view, so a probe pass that took the camera's winding would
// see the walls' back faces and flip their normals away from the lights.
std::filesystem::path double_sided_cornell() {
  const std::filesystem::path dir = specula::test_support::scratch_path("double-sided-cornell");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "assets");
  const std::filesystem::path src = std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes";
  for (const char* f : {"room.bin", "sphere.gltf", "sphere.bin", "box.gltf", "box.bin", "checker.png"})
    std::filesystem::copy_file(src / "assets" / f, dir / "assets" / f);
  nlohmann::json room = nlohmann::json::parse(std::ifstream(src / "assets/room.gltf"));
  for (auto& m : room["materials"]) m["doubleSided"] = true;
  std::ofstream(dir / "assets/room.gltf") << room.dump();
  std::filesystem::copy_file(src / "cornell-mirror.json", dir / "cornell-mirror.json");
  return dir / "cornell-mirror.json";
}

TEST(ProbeEvaluate, DoubleSidedWallsAreLitFromTheirFrontInProbePasses) {
  const std::filesystem::path scene = double_sided_cornell();
  const auto r = evaluate("double-sided", {"--methods", "cube,dual-paraboloid-direct", "--sizes", "64", "--parallax", "off"},
                          std::filesystem::relative(scene, SPECULA_SOURCE_DIR).string());
  // The same bounds as the single-sided room: the bake (Embree) lights double-sided walls from
  // the side the ray arrives on.
  EXPECT_GE(r.at("cube 64 off").map_psnr_db, kMapPsnrBound.at("cube").first);
  EXPECT_GE(r.at("dual-paraboloid-direct 64 off").map_psnr_db, kMapPsnrBound.at("dual-paraboloid-direct").first);
  std::filesystem::remove_all(scene.parent_path());
}

TEST(ProbeEvaluate, ASceneWithoutProbesIsAnError) {
  const std::filesystem::path out = specula::test_support::scratch_path("evaluate-none");
  const auto r = run_specula({"evaluate", fmt::format("{}/scenes/gallery.json", SPECULA_SOURCE_DIR), "-o", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(out / "results.json"));
}

}  // namespace
