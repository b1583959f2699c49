#pragma once
// The draw list: every draw of a pass as (sort key, what to draw, already resolved). The queue
// stage fills it in scene order and sorts it; the record stage (draw_recording.h) walks it,
// applying only the state that changed since the previous draw.
#include <cstdint>
#include <string_view>
#include <vector>

#include "render/sort_key.h"

namespace specula::gpu {
class RenderPipeline;
}

namespace specula::render {

enum class SortMode {
  None,   // scene order: the order draws were added
  State,  // ascending sort key: pass, pipeline, material, front to back (sort_key.h)
};

// "none" / "state"; throws std::invalid_argument for anything else.
SortMode parse_sort_mode(std::string_view text);
std::string_view to_string(SortMode mode);

struct PreparedDraw;

struct DrawCommand {
  uint64_t key = 0;
  uint32_t item = 0;  // index into FrameData::draws, or kBackgroundItem
  // A part of the item's primitive (indices relative to its first index), from cluster culling;
  // index_count 0 draws the whole primitive.
  uint32_t first_index = 0, index_count = 0;
  // Resolved by the queue stage: what the record stage binds and draws.
  const gpu::RenderPipeline* pipeline = nullptr;
  const PreparedDraw* draw = nullptr;  // null for the background
  bool reads_probe = false;            // binds the draw's lookup group (set 2)
  static constexpr uint32_t kBackgroundItem = 0xFFFFFFFFu;
};

// Stable, so equal keys keep scene order and the result is deterministic.
void sort_draw_list(std::vector<DrawCommand>& commands, SortMode mode);

}  // namespace specula::render
