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

// Taken in turn from the three groups (a matcap, a world, an assimp texture, the next matcap, ...),
// each group sorted by path, so that any prefix mixes them. Missing packages give fewer paths.
std::vector<std::filesystem::path> default_image_paths();

struct NamedImage {
  std::string path;
  Rgba8Image image;
};

// Loads up to `max_images` images (0: no limit), stopping before the total would pass
// `max_megapixels` (0: no limit; the first image is always taken), skipping any whose texels
// repeat an earlier one's (assimp ships the same texture under several models).
// `on_loaded(i, n)` reports progress.
std::vector<NamedImage> load_distinct_images(const std::vector<std::filesystem::path>& paths, size_t max_images,
                                             const std::function<void(size_t, size_t)>& on_loaded = {},
                                             double max_megapixels = 0);

}  // namespace specula::compress
