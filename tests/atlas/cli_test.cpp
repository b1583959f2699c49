// `specula bench-atlas`: its JSON on lists whose best packing is known, its errors on bad lists,
// and the default sets (seeded and the bundled scenes' textures) against stb_rect_pack.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>

#include "support/cli.h"

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using specula::test_support::run_specula;

fs::path write_list(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("specula-atlas-cli-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

const nlohmann::json& row(const nlohmann::json& rows, const std::string& packer, uint32_t gutter) {
  for (const auto& r : rows)
    if (r.at("packer") == packer && r.at("gutter") == gutter) return r;
  throw std::runtime_error("no row for " + packer);
}

// Sixteen 64x64 squares tile a 256 page exactly; with a gutter of 2 each tile is 68, four to a
// row: a 272 page, occupancy 65536 / 272^2.
TEST(BenchAtlasCli, JsonOfAKnownTiling) {
  std::string text = "# sixteen squares\n";
  for (int i = 0; i < 16; ++i) text += "64 64\n";
  const fs::path list = write_list("squares.txt", text);
  const auto run = run_specula({"bench-atlas", "--rects", list.string(), "--gutters", "0,2", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.output();
  const auto rows = nlohmann::json::parse(run.out);
  ASSERT_EQ(rows.size(), 6u);  // 2 gutters x 3 packers
  for (const auto& r : rows)
    for (const char* key : {"set", "rects", "gutter", "packer", "occupancy", "page_side", "pack_ms", "points_above_stb", "load_average"})
      EXPECT_TRUE(r.contains(key)) << key << " missing in " << r.dump();
  for (const char* packer : {"maxrects", "skyline", "stb_rect_pack"}) {
    EXPECT_EQ(row(rows, packer, 0).at("page_side"), 256) << packer;
    EXPECT_DOUBLE_EQ(row(rows, packer, 0).at("occupancy").get<double>(), 1.0) << packer;
    EXPECT_EQ(row(rows, packer, 2).at("page_side"), 272) << packer;
    EXPECT_DOUBLE_EQ(row(rows, packer, 2).at("occupancy").get<double>(), 65536.0 / (272.0 * 272.0)) << packer;
  }
  EXPECT_EQ(row(rows, "maxrects", 0).at("rects"), 16);
  EXPECT_EQ(row(rows, "stb_rect_pack", 2).at("points_above_stb"), 0.0);
}

TEST(BenchAtlasCli, BadListsAreOneLineErrorsNamingFileAndLine) {
  const fs::path bad = write_list("bad.txt", "16 16\n\n32 x\n");
  auto run = run_specula({"bench-atlas", "--rects", bad.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "error: " + bad.string() + ":3: expected 'width height' (two whole numbers), got '32 x'\n");
  EXPECT_TRUE(run.out.empty());
  const fs::path zero = write_list("zero.txt", "16 0\n");
  run = run_specula({"bench-atlas", "--rects", zero.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(zero.string() + ":1: sides must be 1 to 16384"), std::string::npos) << run.err;
  const fs::path empty = write_list("empty.txt", "# nothing\n");
  run = run_specula({"bench-atlas", "--rects", empty.string()});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("no rectangles"), std::string::npos) << run.err;
}

// The default run: the four seeded sets and the bundled scenes' textures, MaxRects never below
// stb_rect_pack on any of them.
TEST(BenchAtlasCli, DefaultSetsIncludeTheSceneTextures) {
  const auto run = run_specula({"bench-atlas", "--gutters", "0", "--json"});
  ASSERT_EQ(run.exit_code, 0) << run.output();
  const auto rows = nlohmann::json::parse(run.out);
  std::set<std::string> sets;
  for (const auto& r : rows) {
    sets.insert(r.at("set").get<std::string>());
    EXPECT_GT(r.at("rects").get<int>(), 0) << r.dump();
    if (r.at("packer") == "maxrects") {
      EXPECT_GE(r.at("points_above_stb").get<double>(), 0.0) << r.dump();
    }
  }
  EXPECT_EQ(sets, (std::set<std::string>{"uniform-16-256", "uniform-8-128", "pow2-squares", "aspect-1-8", "scene-textures"}));
}

}  // namespace
