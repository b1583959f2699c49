#include "profile/method_failures.h"

#include <algorithm>
#include <array>

namespace specula::profile {
namespace {

// The weak spots docs/mappings.md derives and the evaluate tests provoke on cornell-mirror.
constexpr std::array kFailures = {
    MethodFailure{"cylindrical", "texels stretch without bound towards the poles, and the map has a seam at -z",
                  "a smeared spot where the mirror reflects straight up or down; a line where it reflects -z"},
    MethodFailure{"hemispherical", "assumes a viewer at infinity in eye space: the map holds for one view direction only",
                  "wrong reflections wherever the camera sees the mirror off-axis; must be rebuilt when the camera turns"},
    MethodFailure{"spherical", "singular at its back pole, and texels stretch without bound towards the disc's rim",
                  "a blurred spot where the mirror reflects the direction opposite the map axis"},
    MethodFailure{"cube", "six faces meet at edges and corners (filtered across faces by Vulkan)",
                  "none on its own: the most accurate map; without parallax its reflections are displaced like all others'"},
    MethodFailure{"dual-paraboloid", "two halves meet at a rim, where a texel covers 4x the solid angle of a central one; 1 - pi/4 of the texels are unused",
                  "softer reflections of the directions near the plane between the two halves"},
    MethodFailure{"equirect", "texels shrink to nothing at the poles, and the map has a seam at +z",
                  "pinched detail where the mirror reflects straight up or down; a line where it reflects +z"},
    MethodFailure{"octahedral", "the lower hemisphere is folded to the corners, so the map creases along the folds",
                  "kinks in reflected straight edges along the fold directions"},
    MethodFailure{"dual-paraboloid-direct", "warps vertices only: triangle edges stay straight where the true image is curved",
                  "bent and misplaced walls on coarse meshes; the error falls with the scene's tessellation"},
    MethodFailure{"cube-traced", "one ray per texel centre: no filtering inside a texel, and its cost is the tracer's, on the CPU",
                  "aliased reflections of fine detail at small sizes; the update time grows with the scene's rays, not its triangles"},
    MethodFailure{"octahedral-traced", "one ray per texel centre, read without mips; the octahedral folds as in octahedral",
                  "aliased reflections of fine detail at small sizes; kinks along the folds as for octahedral"},
};

}  // namespace

std::span<const MethodFailure> known_method_failures() { return kFailures; }

const MethodFailure* known_failure(std::string_view method) {
  const auto it = std::find_if(kFailures.begin(), kFailures.end(), [&](const MethodFailure& f) { return f.method == method; });
  return it == kFailures.end() ? nullptr : &*it;
}

}  // namespace specula::profile
