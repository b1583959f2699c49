// libFuzzer target: scene files (engine/scene's JSON reader and scene loader). Any input may be
// rejected with InputError; any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    specula::scene::load_scene_text(std::string_view(reinterpret_cast<const char*>(data), size),
                                    "/nonexistent/fuzz/scene.json");
  } catch (const specula::InputError&) {
  }
  return 0;
}
