#pragma once
// State-change counters recorded by every render and compute pass: the base of the profiler.
// A bind of the object that is already current is skipped (no Vulkan call) and counted apart.
#include <cstdint>
#include <string>

namespace specula::gpu {

struct PassCounters {
  uint32_t pipeline_binds = 0;
  uint32_t bind_group_binds = 0;
  uint32_t textures_bound = 0;  // distinct textures made current by the bind-group binds of the pass
  uint32_t vertex_buffer_binds = 0;
  uint32_t index_buffer_binds = 0;
  uint32_t push_constant_updates = 0;
  uint32_t draw_calls = 0;       // draws and dispatches
  uint64_t triangles = 0;        // submitted by direct draws (indirect counts are unknown on the CPU)
  uint32_t redundant_pipeline_binds = 0;
  uint32_t redundant_bind_group_binds = 0;
  uint32_t redundant_vertex_buffer_binds = 0;
  uint32_t redundant_index_buffer_binds = 0;

  PassCounters& operator+=(const PassCounters& o);
};

struct PassReport {
  std::string label;
  bool compute = false;
  bool copy = false;  // a texture-to-texture copy (CommandEncoder::copy_texture_to_texture): timed, no counters
  PassCounters counters;
  double gpu_time_ms = -1.0;  // from timestamps around the pass; -1 when unavailable
};

}  // namespace specula::gpu
