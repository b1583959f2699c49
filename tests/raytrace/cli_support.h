#pragma once
// Scene-file variants for the tracer's command-line tests, written to a temporary directory (asset
// paths made absolute so the copy loads from anywhere). Running `specula`: support/cli.h.
#include <filesystem>
#include <string>

namespace specula::raytrace::test {

// A fresh, empty directory under the system temp directory, unique to this process and `name`.
std::filesystem::path fresh_directory(const std::string& name);

// scenes/NAME.json copied to `directory` with absolute asset paths; `diffuse` removes every
// material_override's "reflective"; `extra_probes` adds that many cube probes (probe_0, ...,
// size 8) spread through the room.
std::filesystem::path scene_variant(const std::string& name, const std::filesystem::path& directory, bool diffuse,
                                    int extra_probes = 0);

}  // namespace specula::raytrace::test
