#include "test_images.h"

#include <algorithm>

namespace specula::compress::testing {

std::vector<NamedImage> small_real_images(size_t count) {
  std::vector<NamedImage> out;
  for (const auto& path : default_image_paths()) {
    if (out.size() >= count) break;
    auto loaded = load_distinct_images({path}, 1);
    if (loaded.empty() || loaded[0].image.width > 512 || loaded[0].image.height > 512) continue;
    const bool repeat = std::any_of(out.begin(), out.end(), [&](const NamedImage& n) { return n.image.texels == loaded[0].image.texels; });
    if (!repeat) out.push_back(std::move(loaded[0]));
  }
  return out;
}

Rgba8Image block_mean_image(const Rgba8Image& image) {
  Rgba8Image out = image;
  for (int by = 0; by < image.height; by += 4)
    for (int bx = 0; bx < image.width; bx += 4) {
      const int w = std::min(4, image.width - bx), h = std::min(4, image.height - by);
      int sum[4] = {0, 0, 0, 0};
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          for (int c = 0; c < 4; ++c) sum[c] += image.at(bx + x, by + y)[c];
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          for (int c = 0; c < 4; ++c) out.at(bx + x, by + y)[c] = uint8_t((sum[c] + w * h / 2) / (w * h));
    }
  return out;
}

}  // namespace specula::compress::testing
