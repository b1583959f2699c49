#pragma once
// Shared plumbing of the envmap GPU tests: std430 buffers of vec4 (a vec3 array would be padded to
// 16 bytes anyway, so the data is padded here explicitly), and compute pipelines built from the
// shader files in shaders/tests/ with one bind group and a push-constant block.
#include <glm/glm.hpp>

#include <string>
#include <vector>

#include "gpu/gpu_test_fixture.h"

namespace specula::envmap::testing {

class EnvmapGpuTest : public gpu::testing::GpuTest {
 protected:
  gpu::Buffer input_buffer(const std::vector<glm::vec4>& data, std::string label) {
    return buffer_with(data, gpu::BufferUsage::Storage, std::move(label));
  }

  gpu::Buffer output_buffer(size_t vec4_count, std::string label) {
    return device.create_buffer({.label = std::move(label), .size = vec4_count * sizeof(glm::vec4),
                                 .usage = gpu::BufferUsage::Storage | gpu::BufferUsage::CopySrc});
  }

  // A compute pipeline over `layout` with push constants [0, push_bytes) from the shader file
  // `path` (relative to the shader directory, e.g. "tests/envmap_twin.comp").
  gpu::ComputePipeline compute_pipeline(const std::string& path, const gpu::BindGroupLayout& layout,
                                        uint32_t push_bytes) {
    gpu::PipelineLayout pipeline_layout = device.create_pipeline_layout(
        {.label = path, .bind_group_layouts = {layout},
         .push_constant_ranges = {{gpu::ShaderStage::Compute, 0, push_bytes}}});
    return device.create_compute_pipeline(
        {.label = path, .layout = pipeline_layout,
         .module = device.create_shader_module({.source = {.stage = gpu::ShaderStage::Compute, .path = path}})});
  }

  // One submission: a compute pass of ceil(invocations / 64) groups (local_size_x = 64).
  template <typename Push>
  void dispatch(const gpu::ComputePipeline& pipeline, const gpu::BindGroup& group, const Push& push,
                size_t invocations) {
    gpu::CommandEncoder encoder = device.create_command_encoder({.label = pipeline.label()});
    {
      gpu::ComputePass pass = encoder.begin_compute_pass({.label = pipeline.label()});
      pass.set_pipeline(pipeline);
      pass.set_bind_group(0, group);
      pass.set_push_constants(0, push);
      pass.dispatch(uint32_t((invocations + 63) / 64));
    }
    queue.submit(encoder.finish());
  }

  static gpu::BindGroupLayoutEntry storage_entry(uint32_t binding, bool read_only) {
    return {binding, gpu::ShaderStage::Compute,
            gpu::BufferBindingLayout{.type = read_only ? gpu::BufferBindingType::ReadOnlyStorage
                                                       : gpu::BufferBindingType::Storage}};
  }
};

}  // namespace specula::envmap::testing
