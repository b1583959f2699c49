#pragma once
// engine/gpu: a wgpu-style C++ layer over Vulkan 1.3. It validates what wgpu validates before
// calling Vulkan, tracks image layouts and inserts barriers itself, keeps resources alive while
// in-flight work needs them, and counts every state change per pass.
//
//   gpu::Instance instance;                              // SPECULA_VALIDATION=1 adds the layer
//   gpu::Adapter adapter = instance.request_adapter();   // SPECULA_ADAPTER=name picks one
//   auto [device, queue] = adapter.request_device();
//   gpu::Texture target = device.create_texture({.label = "target", .size = {64, 64},
//       .usage = gpu::TextureUsage::RenderAttachment | gpu::TextureUsage::CopySrc});
//   gpu::CommandEncoder enc = device.create_command_encoder();
//   { gpu::RenderPass pass = enc.begin_render_pass({.color_attachments = {{.view = target.create_view()}}});
//     pass.set_pipeline(pipeline); pass.draw(3); }
//   queue.submit(enc.finish());
//   std::vector<std::byte> pixels = queue.read_texture(target);
#include "gpu/adapter.h"
#include "gpu/bind_group.h"
#include "gpu/buffer.h"
#include "gpu/command_encoder.h"
#include "gpu/device.h"
#include "gpu/error.h"
#include "gpu/format.h"
#include "gpu/instance.h"
#include "gpu/pass_counters.h"
#include "gpu/pipeline.h"
#include "gpu/query_set.h"
#include "gpu/queue.h"
#include "gpu/render_pass.h"
#include "gpu/sampler.h"
#include "gpu/shader_module.h"
#include "gpu/swapchain.h"
#include "gpu/texture.h"
#include "gpu/types.h"
