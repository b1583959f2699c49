#pragma once
// The real images compression is measured on (specula bench-compress, tests/compress): blender-data's
// matcaps and world HDR environments (EXR, tone-mapped by tone_map_to_8bit) and the JPEG and PNG
// textures of assimp-testmodels, all read in place from the Debian packages.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "compress/rgba8_image.h"

namespace specula::compress {

// Matcaps, then world environments, then assimp textures; each group sorted by path. Missing
// packages give fewer paths (possibly none).
std::vector<std::filesystem::path> default_image_paths();

struct NamedImage {
  std::string path;
  Rgba8Image image;
};

// Loads up to `max_images` (0: all) images, skipping any whose texels repeat an earlier one's
// (assimp ships the same texture under several models). `on_loaded(i, n)` reports progress.
std::vector<NamedImage> load_distinct_images(const std::vector<std::filesystem::path>& paths, size_t max_images,
                                             const std::function<void(size_t, size_t)>& on_loaded = {});

}  // namespace specula::compress
