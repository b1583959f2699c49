#include "profile/results_file.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "core/atomic_file.h"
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
