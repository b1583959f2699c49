#include "gpu/swapchain.h"

#include <fmt/format.h>

#include <algorithm>

#include "gpu/error.h"
#include "gpu/vk_convert.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu {
namespace {

VkPresentModeKHR to_vk(PresentMode mode) {
  switch (mode) {
    case PresentMode::Fifo: return VK_PRESENT_MODE_FIFO_KHR;
    case PresentMode::FifoRelaxed: return VK_PRESENT_MODE_FIFO_RELAXED_KHR;
    case PresentMode::Mailbox: return VK_PRESENT_MODE_MAILBOX_KHR;
    case PresentMode::Immediate: return VK_PRESENT_MODE_IMMEDIATE_KHR;
  }
  return VK_PRESENT_MODE_FIFO_KHR;
}

// The formats a swapchain may take, best first: sRGB ones let the hardware encode.
constexpr TextureFormat kSwapchainFormats[] = {TextureFormat::BGRA8UnormSrgb, TextureFormat::RGBA8UnormSrgb,
                                               TextureFormat::BGRA8Unorm, TextureFormat::RGBA8Unorm};

}  // namespace

const char* present_mode_name(PresentMode mode) {
  switch (mode) {
    case PresentMode::Fifo: return "fifo";
    case PresentMode::FifoRelaxed: return "fifo-relaxed";
    case PresentMode::Mailbox: return "mailbox";
    case PresentMode::Immediate: return "immediate";
  }
  return "fifo";
}

Surface::Surface(const Instance& instance, const std::function<VkSurfaceKHR(VkInstance)>& make)
    : instance_(instance.shared()), surface_(make(instance_->instance)) {}

Surface::~Surface() {
  if (surface_) vkDestroySurfaceKHR(instance_->instance, surface_, nullptr);
}

struct Swapchain::State {
  Device device;
  std::shared_ptr<Surface> surface;
  SwapchainDescriptor desc;
  VkSwapchainKHR swapchain = VK_NULL_HANDLE;
  TextureFormat format = TextureFormat::Undefined;
  VkColorSpaceKHR color_space = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  PresentMode mode = PresentMode::Fifo;
  Extent3d size{0, 0, 1};
  std::vector<Texture> images;
  // Signalled by a frame's submission, waited for by its present: one per image, since an
  // image is acquired again only after its previous present has consumed the semaphore.
  std::vector<VkSemaphore> rendered;
  // Signalled by acquire, waited for by the frame's submission. Reusable once that submission
  // is done (timeline value), so a few suffice.
  struct Acquire {
    VkSemaphore semaphore = VK_NULL_HANDLE;
    uint64_t waited_by = 0;  // timeline value of the submission that waited; 0: free
  };
  std::vector<Acquire> acquires;
  int pending_acquire = -1;
  uint32_t image_index = 0;

  const std::shared_ptr<detail::DeviceShared>& d() const { return device.shared(); }

  VkSemaphore new_semaphore() {
    VkSemaphoreCreateInfo info{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore s = VK_NULL_HANDLE;
    detail::check(vkCreateSemaphore(d()->device, &info, nullptr, &s), "vkCreateSemaphore", "Swapchain", desc.label);
    return s;
  }

  int free_acquire() {
    const uint64_t done = d()->completed_value();
    for (size_t i = 0; i < acquires.size(); ++i)
      if (acquires[i].waited_by <= done && int(i) != pending_acquire) return int(i);
    acquires.push_back({new_semaphore(), 0});
    return int(acquires.size() - 1);
  }

  // Every image and semaphore goes: the device must be idle, which also ends every present's
  // semaphore wait (presentation happens in queue order).
  void release() {
    d()->poll(true);
    {
      std::lock_guard lock(d()->mutex);  // the queue is externally synchronised
      vkQueueWaitIdle(d()->queue);
    }
    images.clear();
    for (VkSemaphore s : rendered) vkDestroySemaphore(d()->device, s, nullptr);
    rendered.clear();
    if (pending_acquire >= 0) {
      // An acquire nobody submitted for leaves its semaphore signalled: replace it.
      vkDestroySemaphore(d()->device, acquires[pending_acquire].semaphore, nullptr);
      acquires[pending_acquire] = {new_semaphore(), 0};
      pending_acquire = -1;
    }
    if (swapchain) vkDestroySwapchainKHR(d()->device, swapchain, nullptr);
    swapchain = VK_NULL_HANDLE;
    size = {0, 0, 1};
  }

  void choose_format() {
    uint32_t count = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(d()->physical, surface->raw(), &count, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    vkGetPhysicalDeviceSurfaceFormatsKHR(d()->physical, surface->raw(), &count, formats.data());
    for (TextureFormat f : kSwapchainFormats)
      for (const VkSurfaceFormatKHR& sf : formats)
        if (sf.format == format_info(f).vk && sf.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
          format = f;
          color_space = sf.colorSpace;
          return;
        }
    throw Error(ErrorKind::UnsupportedFormat, "Swapchain", desc.label,
                "the surface offers none of bgra8unorm(-srgb), rgba8unorm(-srgb) in the sRGB colour space");
  }

  void create(uint32_t width, uint32_t height) {
    release();
    VkSurfaceCapabilitiesKHR caps{};
    detail::check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(d()->physical, surface->raw(), &caps),
                  "vkGetPhysicalDeviceSurfaceCapabilitiesKHR", "Swapchain", desc.label);
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == 0xFFFFFFFFu)
      extent = {std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width),
                std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height)};
    if (width == 0 || height == 0 || extent.width == 0 || extent.height == 0) return;  // minimised
    const VkImageUsageFlags usage = detail::to_vk(desc.usage, false);
    if ((caps.supportedUsageFlags & usage) != usage)
      throw Error(ErrorKind::MissingUsage, "Swapchain", desc.label, "the surface does not support the usage asked for");
    uint32_t image_count = caps.minImageCount + 1;
    if (caps.maxImageCount) image_count = std::min(image_count, caps.maxImageCount);
    const std::vector<PresentMode> modes = supported();
    mode = std::find(modes.begin(), modes.end(), desc.present_mode) != modes.end() ? desc.present_mode : PresentMode::Fifo;
    VkSwapchainCreateInfoKHR info{.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
                                  .surface = surface->raw(), .minImageCount = image_count,
                                  .imageFormat = format_info(format).vk, .imageColorSpace = color_space,
                                  .imageExtent = extent, .imageArrayLayers = 1, .imageUsage = usage,
                                  .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                  .preTransform = caps.currentTransform,
                                  .compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR,
                                  .presentMode = to_vk(mode), .clipped = VK_TRUE};
    detail::check(vkCreateSwapchainKHR(d()->device, &info, nullptr, &swapchain), "vkCreateSwapchainKHR", "Swapchain",
                  desc.label);
    uint32_t count = 0;
    vkGetSwapchainImagesKHR(d()->device, swapchain, &count, nullptr);
    std::vector<VkImage> raw(count);
    vkGetSwapchainImagesKHR(d()->device, swapchain, &count, raw.data());
    size = {extent.width, extent.height, 1};
    for (uint32_t i = 0; i < count; ++i) {
      auto t = std::make_shared<TextureState>();
      t->device = d();
      t->desc = {.label = fmt::format("{} image {}", desc.label, i), .size = size, .format = format, .usage = desc.usage};
      t->image = raw[i];
      t->owns_image = false;
      t->layouts.assign(1, VK_IMAGE_LAYOUT_UNDEFINED);
      images.emplace_back(std::move(t));
      rendered.push_back(new_semaphore());
    }
  }

  std::vector<PresentMode> supported() const {
    uint32_t count = 0;
    vkGetPhysicalDeviceSurfacePresentModesKHR(d()->physical, surface->raw(), &count, nullptr);
    std::vector<VkPresentModeKHR> raw(count);
    vkGetPhysicalDeviceSurfacePresentModesKHR(d()->physical, surface->raw(), &count, raw.data());
    std::vector<PresentMode> modes;
    for (PresentMode m : {PresentMode::Fifo, PresentMode::FifoRelaxed, PresentMode::Mailbox, PresentMode::Immediate})
      if (std::find(raw.begin(), raw.end(), to_vk(m)) != raw.end()) modes.push_back(m);
    return modes;
  }
};

Swapchain::Swapchain(const Device& device, std::shared_ptr<Surface> surface, const SwapchainDescriptor& desc)
    : s_(std::make_unique<State>(State{.device = device, .surface = std::move(surface), .desc = desc})) {
  VkBool32 can_present = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(s_->d()->physical, s_->d()->queue_family, s_->surface->raw(), &can_present);
  if (!can_present)
    throw Error(ErrorKind::InvalidDescriptor, "Swapchain", desc.label,
                fmt::format("adapter '{}' cannot present to this surface from its queue", device.adapter().info().name));
  s_->choose_format();
  s_->create(desc.width, desc.height);
}

Swapchain::~Swapchain() {
  try {
    s_->release();
  } catch (const std::exception&) {  // a lost device: nothing left to wait for
  }
  for (auto& a : s_->acquires) vkDestroySemaphore(s_->d()->device, a.semaphore, nullptr);
}

void Swapchain::configure(uint32_t width, uint32_t height, std::optional<PresentMode> mode) {
  if (mode) s_->desc.present_mode = *mode;
  s_->desc.width = width;
  s_->desc.height = height;
  s_->create(width, height);
}

std::optional<Texture> Swapchain::acquire() {
  State& s = *s_;
  if (!s.swapchain) return std::nullopt;
  if (s.pending_acquire >= 0)
    throw Error(ErrorKind::InvalidState, "Swapchain", s.desc.label, "acquire twice without present");
  const int a = s.free_acquire();
  const VkResult result = vkAcquireNextImageKHR(s.d()->device, s.swapchain, UINT64_MAX, s.acquires[a].semaphore,
                                                VK_NULL_HANDLE, &s.image_index);
  if (result == VK_ERROR_OUT_OF_DATE_KHR) return std::nullopt;
  if (result != VK_SUBOPTIMAL_KHR) detail::check(result, "vkAcquireNextImageKHR", "Swapchain", s.desc.label);
  s.pending_acquire = a;
  return s.images[s.image_index];
}

bool Swapchain::present(Queue& queue, const CommandBuffer& commands) {
  State& s = *s_;
  if (s.pending_acquire < 0)
    throw Error(ErrorKind::InvalidState, "Swapchain", s.desc.label, "present without a successful acquire");
  VkSemaphore rendered = s.rendered[s.image_index];
  detail::submit(queue.device(), std::span(&commands, 1), {.wait = s.acquires[s.pending_acquire].semaphore, .signal = rendered});
  s.acquires[s.pending_acquire].waited_by = commands.state()->submission;
  s.pending_acquire = -1;
  VkPresentInfoKHR info{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR, .waitSemaphoreCount = 1, .pWaitSemaphores = &rendered,
                        .swapchainCount = 1, .pSwapchains = &s.swapchain, .pImageIndices = &s.image_index};
  VkResult result;
  {
    std::lock_guard lock(s.d()->mutex);  // the queue is externally synchronised
    result = vkQueuePresentKHR(s.d()->queue, &info);
  }
  if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) return false;
  detail::check(result, "vkQueuePresentKHR", "Swapchain", s.desc.label);
  return true;
}

TextureFormat Swapchain::format() const { return s_->format; }
Extent3d Swapchain::size() const { return s_->size; }
PresentMode Swapchain::present_mode() const { return s_->mode; }
std::vector<PresentMode> Swapchain::supported_present_modes() const { return s_->supported(); }

}  // namespace specula::gpu
