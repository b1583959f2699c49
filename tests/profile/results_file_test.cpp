// results.json and results.csv read back field by field against the table that was written,
// with the Pareto flags against pareto_front.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/error.h"
#include "profile/pareto.h"
#include "profile/results_file.h"
#include "profile_test_support.h"
#include "support/files.h"

namespace specula::profile {
namespace {

std::set<size_t> front_set(const std::vector<MethodResult>& r) {
  const std::vector<size_t> f = pareto_front(r);
  return {f.begin(), f.end()};
}

TEST(ProfileResultsFile, JsonReadsBackFieldByField) {
  const std::vector<MethodResult> results = testing::sample_results();
  const auto path = testing::scratch_dir("json") / "results.json";
  write_results_json(path, results);
  const nlohmann::json j = nlohmann::json::parse(test_support::read_text(path));
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), results.size());
  const std::set<size_t> front = front_set(results);
  EXPECT_FALSE(front.empty());
  for (size_t i = 0; i < results.size(); ++i) {
    const nlohmann::json& o = j[i];
    std::set<std::string> keys;
    for (const auto& [k, v] : o.items()) keys.insert(k);
    EXPECT_EQ(keys, (std::set<std::string>{"mapping", "size", "parallax", "psnr_db", "rmse", "psnr_aa_db", "rmse_aa",
                                           "map_psnr_db", "update_ms", "memory_bytes", "pareto"}));
    const MethodResult back{.mapping = o.at("mapping"), .size = o.at("size"), .parallax = o.at("parallax"),
                            .psnr_db = o.at("psnr_db"), .rmse = o.at("rmse"), .psnr_aa_db = o.at("psnr_aa_db"),
                            .rmse_aa = o.at("rmse_aa"), .map_psnr_db = o.at("map_psnr_db"),
                            .update_ms = o.at("update_ms"), .memory_bytes = o.at("memory_bytes")};
    EXPECT_EQ(back, results[i]) << "row " << i;  // doubles round-trip exactly
    EXPECT_EQ(o.at("pareto").get<bool>(), front.count(i) == 1) << "row " << i;
  }
  // Atomic: no temporary file is left beside it.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(path.parent_path()), {}), 1);
}

TEST(ProfileResultsFile, JsonInfinitePsnrIsNull) {
  std::vector<MethodResult> results = {{.mapping = "cube", .size = 8, .psnr_db = std::numeric_limits<double>::infinity()}};
  const auto path = testing::scratch_dir("json_inf") / "results.json";
  write_results_json(path, results);
  const nlohmann::json j = nlohmann::json::parse(test_support::read_text(path));
  EXPECT_TRUE(j[0].at("psnr_db").is_null());
  EXPECT_EQ(j[0].at("rmse").get<double>(), 0.0);
}

// RFC 4180 fields of one line (quoted fields may hold commas and doubled quotes).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
    else if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

TEST(ProfileResultsFile, CsvReadsBackFieldByField) {
  const std::vector<MethodResult> results = testing::sample_results();
  const auto path = testing::scratch_dir("csv") / "results.csv";
  write_results_csv(path, results);
  std::istringstream in(test_support::read_text(path));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(csv_fields(line), (std::vector<std::string>{"mapping", "size", "parallax", "psnr_db", "rmse", "psnr_aa_db",
                                                        "rmse_aa", "map_psnr_db", "update_ms", "memory_bytes", "pareto"}));
  const std::set<size_t> front = front_set(results);
  size_t row = 0;
  for (; std::getline(in, line); ++row) {
    ASSERT_LT(row, results.size());
    const std::vector<std::string> f = csv_fields(line);
    ASSERT_EQ(f.size(), 11u) << line;
    const MethodResult back{.mapping = f[0], .size = std::stoi(f[1]), .parallax = f[2] == "true",
                            .psnr_db = std::stod(f[3]), .rmse = std::stod(f[4]), .psnr_aa_db = std::stod(f[5]),
                            .rmse_aa = std::stod(f[6]), .map_psnr_db = std::stod(f[7]), .update_ms = std::stod(f[8]),
                            .memory_bytes = std::stoull(f[9])};
    EXPECT_EQ(back, results[row]) << line;
    EXPECT_EQ(f[10], front.count(row) ? "true" : "false") << line;
  }
  EXPECT_EQ(row, results.size());
}

TEST(ProfileResultsFile, UnwritablePathNamesTheFile) {
  const auto path = testing::scratch_dir("bad") / "missing_dir" / "results.json";
  try {
    write_results_json(path, testing::sample_results());
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(ProfileResultsFile, JsonReadsBackAsWritten) {
  std::vector<MethodResult> results = testing::sample_results();
  results[1].psnr_db = std::numeric_limits<double>::infinity();  // identical images: null in the file
  results[2].map_psnr_db = std::numeric_limits<double>::quiet_NaN();  // not measured: null as well
  const auto path = testing::scratch_dir("read") / "results.json";
  write_results_json(path, results);
  std::vector<MethodResult> read = read_results_json(path);
  ASSERT_EQ(read.size(), results.size());
  EXPECT_TRUE(std::isnan(read[2].map_psnr_db));
  read[2].map_psnr_db = results[2].map_psnr_db = 0.0;  // NaN equals nothing, itself included
  EXPECT_EQ(read, results);
}

TEST(ProfileResultsFile, ReadingABadFileNamesItAndThePlace) {
  const auto dir = testing::scratch_dir("read-bad");
  auto error_of = [&](const std::string& text) {
    std::ofstream(dir / "results.json", std::ios::binary) << text;
    try {
      read_results_json(dir / "results.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = (dir / "results.json").string();
  EXPECT_EQ(error_of("[1, }"), file + ":byte 5: not valid JSON");  // the '}', counted from 1
  const std::string row = R"({"mapping": "cube", "size": 64, "parallax": true, "psnr_db": 20, "rmse": 0.1,
                             "psnr_aa_db": 21, "rmse_aa": 0.09, "map_psnr_db": 50, "update_ms": 3, "memory_bytes": 10})";
  EXPECT_EQ(error_of("[" + row + ", {}]"), file + ":[1]: \"mapping\" is not a string");
  std::string bad_size = row;
  bad_size.replace(bad_size.find("64"), 2, "-64");
  EXPECT_EQ(error_of("[" + row + ", " + bad_size + "]"), file + ":[1]: \"size\" is not a count");
  EXPECT_EQ(error_of("{}"), file + ": expected an array of results");
}

}  // namespace
}  // namespace specula::profile
