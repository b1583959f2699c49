#include "scene/gltf_test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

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
  return nlohmann::json::parse(read_text(path));
}

std::string missing_data_message() {
  if (std::filesystem::is_directory(kModelDir)) return "";
  return kModelDir.string() + " is missing: install the test data with `apt-get install assimp-testmodels` (tools/setup.sh)";
}

RunResult run_specula(const std::vector<std::string>& args) {
  std::string command = "'" + kSpecula.string() + "'";
  for (const auto& a : args) command += " '" + a + "'";
  command += " 2>&1";
  RunResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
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
