#pragma once
// Reading and writing environment maps as image files.
//   * single-layer mappings: one image (any size; panoramas are usually 2:1, the rest square);
//   * dual-paraboloid: one 2N×N image, front half left, back half right, or a 2-subimage EXR;
//   * cube: a 6-subimage EXR (faces +x,-x,+y,-y,+z,-z), a 4N×3N horizontal cross
//         (row 1: -x +z +x -z, +y above +z, -y below; the face images are placed as they are, which
//         makes the cross seamless), or six files NAME_px.EXT NAME_nx ... NAME_nz.
// HDR formats (EXR, HDR) keep floats; 8-bit formats (PNG, JPEG) are read as sRGB and written as sRGB.
#include <filesystem>
#include <optional>

#include "envmap/env_map.h"

namespace specula::envmap {

enum class CubeLayout { Subimages, HorizontalCross, SixFiles };

// Cube: `path` itself may be missing when NAME_px.EXT etc. exist. Throws InputError naming the file.
EnvMap load_envmap(const std::filesystem::path& path, Mapping mapping);

// Default cube layout: a 6-subimage file for .exr, a horizontal cross otherwise.
void save_envmap(const std::filesystem::path& path, const EnvMap& map, std::optional<CubeLayout> layout = std::nullopt);

// NAME_px.EXT ... for face 0..5.
std::filesystem::path cube_face_path(const std::filesystem::path& path, int face);

}  // namespace specula::envmap
