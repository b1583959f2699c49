#pragma once
// The bundled scenes/ folder that `demo`, `bench-atlas` and `bench-malloc` default to: the
// installed copy beside an installed `specula`, else the source tree's (core/data_directory.h).
#include <filesystem>

#include "core/data_directory.h"

inline std::filesystem::path bundled_scenes() {
  return specula::data_directory("scenes", SPECULA_SCENE_DIR_DEFAULT);
}
