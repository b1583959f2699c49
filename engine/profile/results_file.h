#pragma once
// The speed-against-accuracy table on disk: results.json for tools and results.csv for
// spreadsheets, each row flagged with whether it is on the Pareto front (profile/pareto.h).
#include <filesystem>
#include <vector>

#include "profile/method_result.h"

namespace specula::profile {

// The keys of a result, in file order: JSON object keys and the CSV header.
inline constexpr const char* kResultKeys[] = {"mapping", "size", "parallax", "psnr_db", "rmse",
                                              "map_psnr_db", "update_ms", "memory_bytes", "pareto"};

// A JSON array of objects with exactly the keys of kResultKeys: the MethodResult fields plus
// "pareto": bool. Non-finite numbers (the infinite PSNR of identical images) are null, which is
// all JSON can say. Written atomically (core/atomic_file.h). Throws InputError naming the path
// when it cannot be written.
void write_results_json(const std::filesystem::path& path, const std::vector<MethodResult>& results);

// Reads what write_results_json wrote (the "pareto" flags are recomputed, not read). Throws
// InputError naming the file, and the element when one is malformed.
std::vector<MethodResult> read_results_json(const std::filesystem::path& path);

// CSV with RFC 4180 quoting and \n line ends: a header row of kResultKeys, one row per result in the same order. Numbers in
// their shortest round-trip form; non-finite numbers are empty fields (as JSON's null); booleans
// true/false; a mapping name with a comma, quote or line break is quoted. Written atomically.
void write_results_csv(const std::filesystem::path& path, const std::vector<MethodResult>& results);

}  // namespace specula::profile
