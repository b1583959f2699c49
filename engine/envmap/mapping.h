#pragma once
// The environment-map parameterizations of docs/mappings.md and what each one's texture looks like.
// A mapping turns a unit direction, given in the map's own frame (see EnvMap::world_to_map), into a
// layer (cube face, paraboloid half) and uv in [0,1]², and a texel back into a direction.
//
// Texture conventions shared by every mapping (and by shaders/envmap.glsl):
//   * uv (0,0) is the top-left corner of the image (row 0 is the top row), uv (1,1) the bottom right;
//   * "up" in the picture is +y wherever a mapping has an up (equirect, cylindrical, disc maps);
//   * cube faces follow the Vulkan/OpenGL face selection table (layers +x,-x,+y,-y,+z,-z).
#include <glm/glm.hpp>

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace specula::envmap {

enum class Mapping {
  Cylindrical,      // s = atan2(x, z)/2π + ½, t = y: equal-area, robust
  CylindricalAtan,  // s = atan(x / z)/2π + ½: the textbook form, kept to show its failure for z < 0
  Hemispherical,    // eye-space disc map, viewer at infinity (Lambert equal-area form of GL_SPHERE_MAP)
  Spherical,        // the same disc formula in a fixed world frame (map axis), local viewer
  Cube,             // six gnomonic faces
  DualParaboloid,   // two paraboloid (stereographic) discs: layer 0 z >= 0, layer 1 z < 0
  Equirect,         // lat-long: s = atan2(x, -z)/2π + ½, t = θ/π
  Octahedral,       // |x|+|y|+|z| = 1 octahedron unfolded into a square, lower half on the corners
};

inline constexpr std::array<Mapping, 8> kAllMappings = {
    Mapping::Cylindrical, Mapping::CylindricalAtan, Mapping::Hemispherical, Mapping::Spherical,
    Mapping::Cube,        Mapping::DualParaboloid,  Mapping::Equirect,      Mapping::Octahedral};

// The seven mappings of the issue: kAllMappings without the textbook cylindrical-atan.
inline constexpr std::array<Mapping, 7> kRobustMappings = {
    Mapping::Cylindrical, Mapping::Hemispherical, Mapping::Spherical, Mapping::Cube,
    Mapping::DualParaboloid, Mapping::Equirect, Mapping::Octahedral};

// Command-line names: cylindrical, cylindrical-atan, hemispherical, spherical, cube,
// dual-paraboloid, equirect, octahedral.
std::string_view mapping_name(Mapping mapping);
std::optional<Mapping> parse_mapping(std::string_view name);
// All names separated by ", " for error messages and help texts.
std::string mapping_names();

// Cube 6, dual-paraboloid 2, the others 1.
int layer_count(Mapping mapping);

// The disc maps use only the texels whose centre lies in the inscribed disc (π/4 of them).
bool is_disc_map(Mapping mapping);
// Whether the point `uv` of a layer is on the part the mapping uses: the inscribed disc
// (|uv - 0.5| <= 0.5) of disc maps, everywhere in the others. A texel is used when its centre is.
bool uv_in_use(Mapping mapping, const glm::dvec2& uv);

// The panoramas (equirect, cylindrical, cylindrical-atan): 2N × N, wrapping around in u, so a
// sampler repeats them in u where the others clamp.
bool is_panorama(Mapping mapping);

// Layer size for a `--size N` request: equirect and cylindrical are 2N × N (square texels at the
// equator), every other layer is N × N.
struct LayerExtent {
  int width = 0;
  int height = 0;
};
LayerExtent layer_extent(Mapping mapping, int size);

// The size N whose layers hold about `texel_count` texels in all ("matched resolution"): used to
// compare mappings at equal memory.
int size_for_texel_count(Mapping mapping, double texel_count);

}  // namespace specula::envmap
