#pragma once
// Hand-built frames for the renderer tests: a quad asset and a camera on the +z axis looking at
// the origin, so expected pixels can be computed from first principles.
#include <filesystem>
#include <memory>
#include <string>

#include "frame/frame_data.h"

namespace specula::render::testing {

// A 2 x 2 m quad in the z = 0 plane, centred on the origin, normal +z, default material.
std::shared_ptr<const scene::ImportedScene> quad_asset();

// Camera at (0, 0, distance) looking down -z, +y up.
frame::FrameData frame_looking_at_origin(uint32_t width, uint32_t height, float distance, float fov_y_degrees);

// The quad placed by `world` with base colour `base` (linear).
frame::DrawItem quad_item(const std::shared_ptr<const scene::ImportedScene>& asset, const glm::mat4& world, glm::vec3 base);

std::filesystem::path source_path(const std::filesystem::path& relative);

}  // namespace specula::render::testing
