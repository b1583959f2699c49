#pragma once
// An environment map: a mapping, the rotation from world space into the map frame, and one image
// per layer (cube: faces +x,-x,+y,-y,+z,-z; dual-paraboloid: front, back). All layers have the
// same size and channel count. For hemispherical maps the rotation is the view the map was built
// for; for spherical maps it is frame_from_axis(map axis).
#include <vector>

#include <glm/glm.hpp>

#include "core/image.h"
#include "envmap/mapping.h"

namespace specula::envmap {

struct EnvMap {
  Mapping mapping = Mapping::Equirect;
  glm::mat3 world_to_map{1.0f};
  std::vector<Image> layers;

  int width() const { return layers.empty() ? 0 : layers[0].width; }
  int height() const { return layers.empty() ? 0 : layers[0].height; }
  int channels() const { return layers.empty() ? 0 : layers[0].channels; }
};

// Black layers of layer_extent(mapping, size).
EnvMap make_envmap(Mapping mapping, int size, int channels);

// Bilinear sample in direction `world_direction` (any vector; see map_directions.h). Addressing per mapping:
// panoramas wrap in u and clamp in v; octahedral uses mirrored borders (a texel across an edge of
// the square is the one mirrored about that edge's midpoint); cube filters seamlessly across faces
// (a tap beyond a face edge is the texel of the neighbouring face in that direction, as Vulkan
// does); disc maps clamp (texels outside the disc are filled by the resampler). Channels beyond the
// image's count are 0.
glm::vec4 sample(const EnvMap& map, const glm::vec3& world_direction);

// The legacy pre-GL_ARB_seamless_cube_map behaviour: each face filtered on its own with
// clamp-to-edge. Only for cube maps; used to measure the seam error.
glm::vec4 sample_cube_clamped_faces(const EnvMap& map, const glm::vec3& world_direction);

// A texel that `sample`'s bilinear filter reads: (layer, x, y) possibly one texel outside the
// layer, resolved with the addressing above (seamless_cube false: clamp each cube face on its own,
// as sample_cube_clamped_faces does). Exposed so that copies of a map (the tracer's padded
// environment) reproduce sample's borders exactly.
struct TexelIndex {
  int layer = 0;
  int x = 0;
  int y = 0;
};
TexelIndex resolve_texel(const EnvMap& map, TexelIndex texel, bool seamless_cube = true);

}  // namespace specula::envmap
