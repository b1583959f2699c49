#pragma once
// The panel's views of a probe read back from the GPU: its map's first layer, and its six cube
// faces side by side (+x -x +y -y +z -z, each as the cube's layer stores it: the map's own layers
// for a cube, else the map resampled to a cube of its height). Both as the panel draws them:
// sRGB-encoded bytes, clamped to [0, 1].
#include <cstddef>
#include <vector>

#include "core/image.h"
#include "envmap/env_map.h"

namespace specula::viewer {

Image cube_faces_strip(const envmap::EnvMap& map);

// An image's RGB as RGBA8 sRGB bytes (alpha opaque), clamped to [0, 1].
std::vector<std::byte> srgb_bytes(const Image& image);

}  // namespace specula::viewer
