// `specula evaluate --roughness` on scenes/cornell-mirror.json (whose mirror is a perfect one):
// roughness 0 on a copy whose mirror the file makes rough is the mirror evaluation itself, and a
// rough evaluation traces and renders the glossy reflection term instead
// (docs/commands/evaluate.md). Small images and one cube size
// keep each run to a few seconds.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/cli.h"

namespace {

using specula::test_support::run_specula;

struct Evaluation {
  int exit_code = 0;
  std::string output;
  nlohmann::json results;  // results.json; null when none was written
  bool chart = false;      // roughness.png written
};

const std::filesystem::path kCornell = std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes/cornell-mirror.json";

// Under this build tree, not /tmp: another checkout's ctest may run the same test at once.
std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::path(SPECULA_BINARY_DIR) / "tests/profile/scratch" / ("roughness-" + name);
}

// cornell-mirror.json with its mirror's roughness set to `roughness` in the file, assets by
// absolute path so the copy loads from the scratch folder.
std::filesystem::path cornell_with_mirror_roughness(double roughness) {
  nlohmann::json scene = nlohmann::json::parse(std::ifstream(kCornell));
  for (auto& [name, path] : scene["assets"]["gltf"].items()) path = (kCornell.parent_path() / path.get<std::string>()).string();
  int mirrors = 0;
  for (auto& entity : scene["entities"])
    if (entity.contains("material_override") && entity["material_override"].contains("reflective")) {
      entity["material_override"]["roughness"] = roughness;
      ++mirrors;
    }
  EXPECT_EQ(mirrors, 1);
  const std::filesystem::path dir = scratch("scene");
  std::filesystem::create_directories(dir);
  const std::filesystem::path out = dir / "cornell-rough-mirror.json";
  std::ofstream(out) << scene.dump(2);
  return out;
}

Evaluation evaluate(const std::string& name, const std::vector<std::string>& args,
                    const std::filesystem::path& scene = kCornell) {
  const std::filesystem::path dir = scratch(name);
  std::filesystem::remove_all(dir);
  std::vector<std::string> command = {"evaluate", scene.string(), "-o", dir.string(), "--width", "160", "--height", "90",
                                      "--methods", "cube", "--sizes", "32", "--parallax", "off", "--reference-spp", "8"};
  command.insert(command.end(), args.begin(), args.end());
  const auto r = run_specula(command);
  Evaluation run{r.exit_code, r.output(), nullptr, std::filesystem::exists(dir / "roughness.png")};
  if (std::ifstream in(dir / "results.json"); in) run.results = nlohmann::json::parse(in);
  std::filesystem::remove_all(dir);
  return run;
}

TEST(ProbeEvaluate, RoughnessZeroIsTheMirrorEvaluation) {
  const Evaluation mirror = evaluate("mirror", {});
  // The option must override the file: its mirror here is rough, the evaluation must not be.
  const Evaluation zero = evaluate("zero", {"--roughness", "0"}, cornell_with_mirror_roughness(0.5));
  ASSERT_EQ(mirror.exit_code, 0) << mirror.output;
  ASSERT_EQ(zero.exit_code, 0) << zero.output;
  ASSERT_EQ(mirror.results.size(), 1u);
  ASSERT_EQ(zero.results.size(), 1u);
  EXPECT_FALSE(mirror.results[0].contains("roughness"));
  EXPECT_EQ(zero.results[0].at("roughness").get<double>(), 0.0);
  // The same reference rays and the same rendered frame: the same error, to the last bit.
  EXPECT_EQ(zero.results[0].at("psnr_db").get<double>(), mirror.results[0].at("psnr_db").get<double>());
  EXPECT_FALSE(zero.chart);  // one roughness: nothing to chart
}

TEST(ProbeEvaluate, RoughEvaluationMeasuresTheGlossyTerm) {
  const Evaluation run = evaluate("sweep", {"--roughness", "0,0.5"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_EQ(run.results.size(), 2u);
  EXPECT_EQ(run.results[0].at("roughness").get<double>(), 0.0);
  EXPECT_EQ(run.results[1].at("roughness").get<double>(), 0.5);
  // Both the reference and the frame change with the roughness: a blurred probe against a
  // blurred truth does not score what the mirror scored (measured 24.2 dB at 0, 21.8 at 0.5).
  EXPECT_GT(std::abs(run.results[1].at("psnr_aa_db").get<double>() - run.results[0].at("psnr_aa_db").get<double>()), 1.0);
  EXPECT_TRUE(run.chart);
}

TEST(ProbeEvaluate, RoughnessOutsideZeroToOneIsAnError) {
  const Evaluation run = evaluate("bad", {"--roughness", "0,1.5"});
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("--roughness: '1.5' is not a roughness in [0, 1]"), std::string::npos) << run.output;
  EXPECT_TRUE(run.results.is_null());
}

}  // namespace
