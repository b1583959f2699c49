#include "scene/gltf_test_support.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "support/files.h"

namespace specula::scene::test {

std::vector<std::string> model_files() {
  std::vector<std::string> files;
  if (!std::filesystem::is_directory(kModelDir)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kModelDir)) {
    const auto ext = entry.path().extension().string();
    if (entry.is_regular_file() && (ext == ".gltf" || ext == ".glb"))
      files.push_back(std::filesystem::relative(entry.path(), kModelDir).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

nlohmann::json report_for(const std::string& relative) {
  const auto path = kReportDir / (relative + ".json");
  if (!std::filesystem::exists(path)) return nullptr;
  return nlohmann::json::parse(test_support::read_text(path));
}

std::string missing_data_message() {
  if (std::filesystem::is_directory(kModelDir)) return "";
  return kModelDir.string() + " is missing: install the test data with `apt-get install assimp-testmodels` (tools/setup.sh)";
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::filesystem::path fresh_temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("specula-gltf-test-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace specula::scene::test
