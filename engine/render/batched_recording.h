#pragma once
// The record stage of a batched pass (MaterialBinding::Atlas, batch_buffers.h): walks the sorted
// list like record_draws, binding only what changed, but draws each run of commands that share
// pipeline, page group, lookup and buffers through BatchBuffers::draw_run, as one call where
// the device has multi-draw-indirect. The model matrix comes from the item table, not a push.
#include <glm/glm.hpp>

#include <vector>

#include "gpu/render_pass.h"
#include "render/batch_buffers.h"
#include "render/draw_list.h"
#include "render/forward_renderer.h"

namespace specula::render {

void record_batched(gpu::RenderPass& pass, const std::vector<DrawCommand>& list, const gpu::BindGroup& frame_group,
                    glm::ivec4 view, BatchBuffers& batch, FrameStats& stats);

}  // namespace specula::render
