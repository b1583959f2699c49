#pragma once
// Running the specula binary from the tracer's tests, and scene-file variants written to a
// temporary directory (asset paths made absolute so the copy loads from anywhere).
#include <filesystem>
#include <string>
#include <vector>

namespace specula::raytrace::test {

struct RunResult {
  int exit_code = -1;  // 128 + signal when killed by one
  std::string output;  // stdout and stderr
};

// Runs SPECULA_BINARY_DIR/specula with `args`, waiting for it.
RunResult run_specula(const std::vector<std::string>& args);

// A fresh, empty directory under the system temp directory, unique to this process and `name`.
std::filesystem::path fresh_directory(const std::string& name);

// scenes/NAME.json copied to `directory` with absolute asset paths; `diffuse` removes every
// material_override's "reflective"; `extra_probes` adds that many cube probes (probe_0, ...,
// size 8) spread through the room.
std::filesystem::path scene_variant(const std::string& name, const std::filesystem::path& directory, bool diffuse,
                                    int extra_probes = 0);

std::string file_bytes(const std::filesystem::path& path);


}  // namespace specula::raytrace::test
