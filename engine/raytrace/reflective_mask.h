#pragma once
// Which pixels of the camera view show a mirror: the pixels where a probe method's reflection
// lookup happens, so that reflection errors can be measured on them alone. The renderer's probe
// pass and the error statistics share this rule.
#include <cstdint>
#include <vector>

#include "raytrace/frame_tracer.h"

namespace specula::raytrace {

// One byte per pixel of frame.camera (row 0 at the top, like trace_image): 1 when the primary ray
// through the pixel centre first sees (culled faces and alpha cut-outs passed through, as the
// rasterizer draws) a draw item with `reflective` and reflectivity > 0, else 0. Throws
// std::invalid_argument when the camera has no image size. With `probe` >= 0, only the mirrors
// that read FrameData::probes[probe] count: the pixels that probe's method is judged on.
std::vector<uint8_t> reflective_pixel_mask(const FrameTracer& tracer, int threads = 0, int probe = -1);

}  // namespace specula::raytrace
