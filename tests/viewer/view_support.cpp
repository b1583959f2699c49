#include "view_support.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <OpenImageIO/imagebuf.h>

#include <cstdlib>
#include <fstream>
#include <functional>

#include "support/files.h"

namespace specula::test_support {

namespace fs = std::filesystem;

fs::path view_scratch(const std::string& name) {
  const fs::path dir = fs::path(SPECULA_BINARY_DIR) / "test-output" / "view";
  fs::create_directories(dir);
  return dir / name;
}

ViewResult run_view(const std::vector<std::string>& args, const std::string& name, const fs::path& pid_file) {
  const fs::path err = view_scratch(name + ".stderr");
  fs::remove(err);
  const std::string pid = pid_file.empty() ? "" : "sh -c 'echo $$ > \"$0\"; exec \"$@\"' '" + pid_file.string() + "' ";
  // Each run starts its search for a free display at its own number: two tests that start Xvfb at
  // the same moment (ctest -j) would otherwise race for the same one.
  const std::string first_display = std::to_string(100 + std::hash<std::string>{}(name) % 800);
  // Our own authority file: xvfb-run then makes no temporary folder of its own, whose removal
  // has failed now and then under ctest -j2 and turned the viewer's exit code into xvfb-run's 5.
  const fs::path auth = view_scratch(name + ".xauth");
  fs::remove(auth);
  std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY xvfb-run -a -n " + first_display + " -f '" + auth.string() +
                    "' -s '-screen 0 1280x1024x24' " + pid + "'" +
                    std::string(SPECULA_BINARY_DIR) + "/specula' view";
  for (const std::string& a : args) cmd += " '" + a + "'";
  cmd += " > /dev/null 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  fs::remove(auth);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), read_text(err)};
}

Pixels read_png(const fs::path& path) {
  OIIO::ImageBuf buf(path.string());
  Pixels p;
  if (!buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) return p;
  const OIIO::ImageSpec& spec = buf.spec();
  p.width = spec.width;
  p.height = spec.height;
  p.rgba.resize(size_t(p.width) * p.height * 4);
  buf.get_pixels(OIIO::ROI(0, p.width, 0, p.height, 0, 1, 0, 4), OIIO::TypeDesc::UINT8, p.rgba.data());
  return p;
}

int max_difference(const Pixels& a, const Pixels& b, bool inside, int x0, int y0, int x1, int y1) {
  int worst = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const bool in = x >= x0 && x < x1 && y >= y0 && y < y1;
      if (in != inside) continue;
      for (int c = 0; c < 4; ++c) {
        const size_t i = (size_t(y) * a.width + x) * 4 + c;
        worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
      }
    }
  return worst;
}

fs::path write_events(const std::string& name, const std::string& text) {
  const fs::path p = view_scratch(name);
  std::ofstream(p) << text;
  return p;
}

fs::path copy_scene(const std::string& scene, const std::string& name,
                    const std::vector<std::pair<std::string, std::string>>& replacements) {
  std::string text = read_text(scene);
  for (size_t at = 0; (at = text.find("\"assets/", at)) != std::string::npos;)  // the copy lives elsewhere
    text.replace(at, 8, "\"" + std::string(SPECULA_SOURCE_DIR) + "/scenes/assets/");
  for (const auto& [from, to] : replacements) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from << " is not in " << scene;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const fs::path out = view_scratch(name);
  std::ofstream(out) << text;
  return out;
}

}  // namespace specula::test_support
