#pragma once
// Shared helpers of the glTF tests: where the models and the validator's reports are, and scratch
// files. Running `specula info` and reading files back: support/cli.h, support/files.h.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace specula::scene::test {

// Debian assimp-testmodels; the tests fail (not skip) when it is missing.
inline const std::filesystem::path kModelDir = "/usr/share/assimp/models/glTF2";
inline const std::filesystem::path kReportDir = std::filesystem::path(SPECULA_SOURCE_DIR) / "tests/data/gltf-validator";

// Every .gltf/.glb below kModelDir, as paths relative to it, sorted.
std::vector<std::string> model_files();
nlohmann::json report_for(const std::string& relative);
// "" with a message naming the package when kModelDir is missing.
std::string missing_data_message();

void write_text(const std::filesystem::path& path, const std::string& text);
std::filesystem::path fresh_temp_dir(const std::string& name);

}  // namespace specula::scene::test
