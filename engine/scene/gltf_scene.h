#pragma once
// Everything specula imports from one glTF file, as plain data with indices instead of pointers,
// so the scene module can copy it into the ECS and the renderer can upload it without tinygltf.
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/gltf_stats.h"
#include "scene/light.h"
#include "scene/material.h"
#include "scene/mesh.h"

namespace specula::scene {

enum class PixelFormat { Rgba8, Rgba32Float };  // Rgba32Float for 16-bit source images
enum class ColorSpace { Srgb, Linear };        // Srgb when a material uses it as colour data

// One mip level, tightly packed rows, top row first, 4 channels.
struct MipLevel {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba8;  // PixelFormat::Rgba8: width * height * 4 bytes
  std::vector<float> rgba32f;       // PixelFormat::Rgba32Float: width * height * 4 floats
};

struct ImportedImage {
  std::string name;  // glTF name, else the uri, else "image N"
  PixelFormat format = PixelFormat::Rgba8;
  ColorSpace color_space = ColorSpace::Linear;
  std::vector<MipLevel> mips;  // full chain: mips[0] is the image, the last one is 1x1

  int width() const { return mips.empty() ? 0 : mips[0].width; }
  int height() const { return mips.empty() ? 0 : mips[0].height; }
};

struct Camera {
  std::string name;
  enum class Type { Perspective, Orthographic } type = Type::Perspective;
  float yfov = 0.8f;                    // radians (perspective)
  std::optional<float> aspect_ratio;    // perspective; absent means "use the viewport's"
  float xmag = 1.0f, ymag = 1.0f;       // half extents (orthographic)
  float znear = 0.1f;
  std::optional<float> zfar;            // absent for an infinite perspective projection
};

inline constexpr int kNoParent = -1;

struct Node {
  std::string name;
  int parent = kNoParent;
  std::vector<int> children;
  // The local transform as glTF gives it: either TRS or a matrix (then decomposed into TRS when
  // possible; `local` is exact in both cases).
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  glm::vec3 scale{1.0f};
  bool has_matrix = false;
  glm::mat4 local{1.0f};
  glm::mat4 world{1.0f};  // parent's world * local
  int mesh = -1;          // index into ImportedScene::meshes
  int camera = -1;        // index into ImportedScene::cameras
  int light = -1;         // index into ImportedScene::lights (KHR_lights_punctual)
};

struct ImportedScene {
  std::string source;  // the file it came from
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<ImportedImage> images;
  std::vector<Camera> cameras;
  // KHR_lights_punctual, in the extension's units (lux, candela); a node's light shines down its -Z.
  std::vector<Light> lights;
  std::vector<Node> nodes;
  std::vector<int> root_nodes;  // roots of the default scene (or of scene 0, or every parentless node)
  GltfStats stats;              // counts with the glTF-Validator's meaning
  std::vector<std::string> warnings;  // things skipped: points, lines, unsupported extensions
};

}  // namespace specula::scene
