#pragma once
// Every Vulkan test derives from GpuTest: it opens the default adapter (lavapipe unless
// SPECULA_ADAPTER says otherwise) with VK_LAYER_KHRONOS_validation on, and fails the test if the
// layer reported anything.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "gpu/gpu.h"

namespace specula::gpu::testing {

class GpuTest : public ::testing::Test {
 protected:
  GpuTest()
      : instance_({.label = "test instance", .validation = true}),
        adapter_(instance_.request_adapter()),
        device_queue_(adapter_.request_device({.label = "test device"})),
        device(device_queue_.first),
        queue(device_queue_.second) {}

  void TearDown() override {
    device.poll(true);
    for (const std::string& m : instance_.validation_messages()) ADD_FAILURE() << "validation: " << m;
  }

  ShaderModule shader(ShaderStage stage, std::string name, std::string code) {
    return device.create_shader_module({.source = {.stage = stage, .path = std::move(name), .code = std::move(code)}});
  }

  template <typename T>
  Buffer buffer_with(const std::vector<T>& data, BufferUsage usage, std::string label = "data") {
    Buffer b = device.create_buffer({.label = std::move(label), .size = data.size() * sizeof(T), .usage = usage | BufferUsage::CopyDst});
    queue.write_buffer(b, 0, std::as_bytes(std::span(data)));
    return b;
  }

  template <typename T>
  std::vector<T> read_as(const Buffer& b) {
    std::vector<std::byte> bytes = queue.read_buffer(b);
    std::vector<T> out(bytes.size() / sizeof(T));
    std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
    return out;
  }

  Instance instance_;
  Adapter adapter_;
  std::pair<Device, Queue> device_queue_;
  Device& device;
  Queue& queue;
};

}  // namespace specula::gpu::testing
