#pragma once
// View dependence (docs/mappings.md): a hemispherical map is indexed by EYE-space reflection vectors
// with the viewer at infinity, so it holds for the view it was built for only; a spherical map is
// indexed by WORLD-space vectors about a fixed axis, so one map serves every view.
//
// view_turn_error builds the map for a camera looking down -z, turns the camera by `turn_degrees`
// about +y, and compares what the stale map returns for the reflection vectors with what a map
// rebuilt for the new view returns: relative RMS over `directions` world reflection vectors.
#include <cstddef>

#include "envmap/resample.h"

namespace specula::envmap {

// World-to-eye rotation of a camera that looked down -z and turned by `degrees` about +y.
glm::mat3 turned_view(float degrees);

double view_turn_error(Mapping mapping, const Radiance& environment, int size, float turn_degrees,
                       size_t directions = 20000);

}  // namespace specula::envmap
