#pragma once
// Images the compress tests share: a few real ones from the default set (skipped when the data
// packages are missing) and small synthetic ones.
#include <vector>

#include "compress/image_set.h"
#include "compress/rgba8_image.h"

namespace specula::compress::testing {

// The first `count` distinct images of default_image_paths() whose size is at most 512x512 (so
// tests stay quick), in the set's order.
std::vector<NamedImage> small_real_images(size_t count);

// Each 4x4 block replaced by its mean colour (partial blocks by the mean of their real texels): the
// best any encoder that emits one colour per block could do; a working encoder must beat it.
Rgba8Image block_mean_image(const Rgba8Image& image);

}  // namespace specula::compress::testing
