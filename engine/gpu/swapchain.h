#pragma once
// Presenting to a window: a Surface (made by the window system from the instance, e.g. GLFW's
// glfwCreateWindowSurface) and a Swapchain of images on it. Only `specula view` uses these; the
// rest of the engine stays headless. The instance needs the surface extensions
// (InstanceDescriptor::extensions) and the device VK_KHR_swapchain (DeviceDescriptor::swapchain).
//
//   gpu::Swapchain swapchain(device, surface, {.width = 640, .height = 360});
//   if (std::optional<gpu::Texture> image = swapchain.acquire()) {
//     gpu::CommandEncoder enc = device.create_command_encoder();
//     ... draw into image->create_view() ...
//     enc.prepare_for_present(*image);
//     if (!swapchain.present(queue, enc.finish())) swapchain.configure(new_width, new_height);
//   }
#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu/command_encoder.h"
#include "gpu/device.h"
#include "gpu/instance.h"
#include "gpu/queue.h"
#include "gpu/texture.h"

namespace specula::gpu {

class Surface {
 public:
  // `make` creates the platform surface on the instance (and throws when it cannot); the
  // Surface destroys it.
  Surface(const Instance& instance, const std::function<VkSurfaceKHR(VkInstance)>& make);
  ~Surface();
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;
  VkSurfaceKHR raw() const { return surface_; }

 private:
  std::shared_ptr<detail::InstanceShared> instance_;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

enum class PresentMode { Fifo, FifoRelaxed, Mailbox, Immediate };
const char* present_mode_name(PresentMode mode);

struct SwapchainDescriptor {
  std::string label = "swapchain";
  uint32_t width = 0, height = 0;  // the window's framebuffer size; 0 (minimised): no images
  PresentMode present_mode = PresentMode::Fifo;  // unsupported modes fall back to Fifo (always there)
  TextureUsage usage = TextureUsage::RenderAttachment | TextureUsage::CopySrc;
};

class Swapchain {
 public:
  // Throws Error when the device's queue cannot present to the surface or the surface lacks the
  // usage asked for.
  Swapchain(const Device& device, std::shared_ptr<Surface> surface, const SwapchainDescriptor& desc);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Recreates the images for a new framebuffer size (after a resize, or when present or acquire
  // said the swapchain is out of date). A zero size releases them until the next configure.
  void configure(uint32_t width, uint32_t height, std::optional<PresentMode> mode = std::nullopt);
  // The next image to draw into; nullopt when there are no images (zero size) or the swapchain
  // is out of date (configure, then try again).
  std::optional<Texture> acquire();
  // Submits the frame (its first command waits for the acquired image) and presents it. False
  // when the swapchain is out of date or suboptimal: configure before the next frame.
  bool present(Queue& queue, const CommandBuffer& commands);

  TextureFormat format() const;
  Extent3d size() const;  // {0, 0} while it has no images
  PresentMode present_mode() const;
  std::vector<PresentMode> supported_present_modes() const;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace specula::gpu
