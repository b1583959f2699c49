// Push constants of the forward passes (forward_renderer.cpp ObjectPush), vertex stage.
#ifndef SPECULA_FORWARD_OBJECT_GLSL
#define SPECULA_FORWARD_OBJECT_GLSL
#include "common/multiview.glsl"
layout(push_constant) uniform Object {
  mat4 model;   // object -> world
  ivec4 view;   // x: first view of the pass (a per-face probe pass renders face x); y: paraboloid layer
} object;
// The frame view this vertex is rendered for: the pass's first view plus the multiview index.
int forward_view_index() { return object.view.x + SPECULA_VIEW_INDEX; }
#endif  // SPECULA_FORWARD_OBJECT_GLSL
