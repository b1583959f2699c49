#pragma once
// What the `specula view` tests share: running the viewer under a fresh Xvfb server, reading its
// screenshots back with OIIO (a decoder we did not write), comparing pixels, scratch files and
// scene copies that keep their assets.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace specula::test_support {

std::filesystem::path view_scratch(const std::string& name);

struct ViewResult {
  int exit_code = -1;
  std::string err;
};

// specula view ARGS in a fresh Xvfb server (xvfb-run -a picks a free display), never an existing
// DISPLAY, with SPECULA_VALIDATION as ctest sets it. With `pid_file`, specula's process id is
// written there first (so a test can stop it).
ViewResult run_view(const std::vector<std::string>& args, const std::string& name,
                    const std::filesystem::path& pid_file = {});

struct Pixels {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  const uint8_t* at(int x, int y) const { return rgba.data() + (size_t(y) * width + x) * 4; }
};
// RGBA8 of any image OIIO reads, as stored.
Pixels read_png(const std::filesystem::path& path);

// The largest difference of any channel, in 1/255 steps, inside [x0, x1) x [y0, y1) or outside it.
int max_difference(const Pixels& a, const Pixels& b, bool inside = false, int x0 = 0, int y0 = 0, int x1 = 0, int y1 = 0);

std::filesystem::path write_events(const std::string& name, const std::string& text);

// A copy of a bundled scene under the scratch folder, its asset paths made absolute, with each
// (from, to) replacement made once (a replacement that does not match fails the test).
std::filesystem::path copy_scene(const std::string& scene, const std::string& name,
                                 const std::vector<std::pair<std::string, std::string>>& replacements = {});

}  // namespace specula::test_support
