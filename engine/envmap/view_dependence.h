#pragma once
// View dependence (docs/mappings.md): a hemispherical map is indexed by EYE-space reflection vectors
// with the viewer at infinity, so it holds for the view it was built for only; every other mapping
// is indexed by WORLD-space vectors (the spherical map about a fixed axis), so one map serves every
// view.
//
// view_turn_error builds the map for a camera looking down -z, turns the camera by `turn_degrees`
// about +y, and looks the map up as the renderer would for the new view (eye-space vectors of the
// new view for the hemispherical map, world vectors for the others). Each lookup is compared with
// the environment itself in the reflected direction: relative RMS over `directions` world
// reflection vectors. The same is measured for a map rebuilt for the new view (for the
// world-space mappings the rebuild is the same map, so it is not made again).
#include <cstddef>

#include "envmap/resample.h"

namespace specula::envmap {

// World-to-eye rotation of a camera that looked down -z and turned by `degrees` about +y.
glm::mat3 turned_view(float degrees);

struct ViewTurnError {
  double stale = 0.0;  // the map built before the turn, against the environment
  double fresh = 0.0;  // a map built for the view after the turn, against the environment
};

ViewTurnError view_turn_error(Mapping mapping, const Radiance& environment, int size, float turn_degrees,
                              size_t directions = 20000);

}  // namespace specula::envmap
