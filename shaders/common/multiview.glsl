// SPECULA_VIEW_INDEX: the view being rendered in a multiview pass (0 outside multiview).
// Shaders use this instead of gl_ViewIndex. Where a driver renders multiview incorrectly
// (lavapipe in Mesa 22.3 draws every view into layer 0), engine/gpu replays the pass once per
// view and sets these specialization constants; elsewhere the native gl_ViewIndex is used.
// Constant ids 200/201 are reserved for this (engine/gpu/multiview_emulation.h).
#extension GL_EXT_multiview : require
layout(constant_id = 200) const bool specula_multiview_emulated = false;
layout(constant_id = 201) const int specula_emulated_view_index = 0;
#define SPECULA_VIEW_INDEX (specula_multiview_emulated ? specula_emulated_view_index : int(gl_ViewIndex))
