#include "profile/results_file.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/whole_file.h"
#include "profile/pareto.h"

namespace specula::profile {
namespace {

std::vector<bool> pareto_flags(const std::vector<MethodResult>& results) {
  std::vector<bool> flags(results.size(), false);
  for (size_t i : pareto_front(results)) flags[i] = true;
  return flags;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void write_results_json(const std::filesystem::path& path, const std::vector<MethodResult>& results) {
  const std::vector<bool> pareto = pareto_flags(results);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (size_t i = 0; i < results.size(); ++i) {
    const MethodResult& r = results[i];
    rows.push_back({{"mapping", r.mapping}, {"size", r.size}, {"parallax", r.parallax}, {"psnr_db", number(r.psnr_db)},
                    {"rmse", number(r.rmse)}, {"map_psnr_db", number(r.map_psnr_db)},
                    {"update_ms", number(r.update_ms)}, {"memory_bytes", r.memory_bytes},
                    {"pareto", bool(pareto[i])}});
  }
  write_text_atomically(path, rows.dump(2) + "\n");
}

std::vector<MethodResult> read_results_json(const std::filesystem::path& path) {
  const std::string text = read_whole_file(path);
  const nlohmann::json rows = nlohmann::json::parse(text, nullptr, false);
  if (rows.is_discarded() || !rows.is_array()) throw InputError(path.string(), "not a JSON array of results");
  // null is how a non-finite number was written; it reads back as +inf for a PSNR (identical
  // images) and NaN otherwise.
  const auto real = [](const nlohmann::json& v, double null_value) { return v.is_null() ? null_value : v.get<double>(); };
  std::vector<MethodResult> results;
  for (size_t i = 0; i < rows.size(); ++i) {
    const nlohmann::json& r = rows[i];
    try {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      results.push_back({.mapping = r.at("mapping").get<std::string>(), .size = r.at("size").get<int>(),
                         .parallax = r.at("parallax").get<bool>(), .psnr_db = real(r.at("psnr_db"), INFINITY),
                         .rmse = real(r.at("rmse"), nan), .map_psnr_db = real(r.at("map_psnr_db"), nan),
                         .update_ms = real(r.at("update_ms"), nan), .memory_bytes = r.at("memory_bytes").get<uint64_t>()});
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path.string(), fmt::format("result {}: {}", i, e.what()));
    }
  }
  return results;
}

void write_results_csv(const std::filesystem::path& path, const std::vector<MethodResult>& results) {
  const std::vector<bool> pareto = pareto_flags(results);
  std::string text;
  for (const char* key : kResultKeys) text += fmt::format("{}{}", text.empty() ? "" : ",", key);
  text += "\n";
  for (size_t i = 0; i < results.size(); ++i) {
    const MethodResult& r = results[i];
    // In kResultKeys order.
    text += fmt::format("{},{},{},{},{},{},{},{},{}\n", csv_text(r.mapping), r.size, r.parallax, csv_number(r.psnr_db),
                        csv_number(r.rmse), csv_number(r.map_psnr_db), csv_number(r.update_ms), r.memory_bytes,
                        bool(pareto[i]));
  }
  write_text_atomically(path, text);
}

}  // namespace specula::profile
