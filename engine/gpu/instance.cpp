#include <atomic>
#include "gpu/instance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "core/malloc_tuning.h"
#include "gpu/error.h"
#include "gpu/vulkan_context.h"

namespace specula::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::atomic<std::size_t> g_process_validation_messages{0};

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                VkDebugUtilsMessageTypeFlagsEXT types,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  // Loader chatter about other drivers' manifests arrives as GENERAL warnings; it is not a
  // validation finding. Everything the validation layer says at warning level or above counts.
  const bool is_validation = types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
  const bool is_error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  if (!is_validation && !is_error) return VK_FALSE;
  auto* shared = static_cast<detail::InstanceShared*>(user);
  std::string msg = data && data->pMessage ? data->pMessage : "(no message)";
  std::fprintf(stderr, "vulkan validation: %s\n", msg.c_str());
  g_process_validation_messages.fetch_add(1);
  std::lock_guard lock(shared->messages_mutex);
  shared->messages.push_back(std::move(msg));
  return VK_FALSE;
}

bool layer_available(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return std::strcmp(l.layerName, name) == 0; });
}

int type_rank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

}  // namespace

Instance::Instance(const InstanceDescriptor& desc) : shared_(std::make_shared<detail::InstanceShared>()) {
  apply_malloc_tuning();  // before the driver starts any thread
  const char* env = std::getenv("SPECULA_VALIDATION");
  const bool validation = desc.validation || (env && std::strcmp(env, "1") == 0);
  if (validation && !layer_available(kValidationLayer))
    throw Error(ErrorKind::InvalidDescriptor, "Instance", desc.label,
                "validation requested but VK_LAYER_KHRONOS_validation is not installed "
                "(Debian package vulkan-validationlayers)");

  VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO, .pApplicationName = "specula",
                        .applicationVersion = 1, .pEngineName = "specula", .engineVersion = 1,
                        .apiVersion = VK_API_VERSION_1_3};
  std::vector<const char*> layers, extensions;
  if (validation) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  for (const std::string& e : desc.extensions) extensions.push_back(e.c_str());
  VkDebugUtilsMessengerCreateInfoEXT messenger_info{
      .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
      .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
      .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
      .pfnUserCallback = on_debug_message,
      .pUserData = shared_.get()};
  VkInstanceCreateInfo info{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                            .pNext = validation ? &messenger_info : nullptr,
                            .pApplicationInfo = &app,
                            .enabledLayerCount = uint32_t(layers.size()),
                            .ppEnabledLayerNames = layers.data(),
                            .enabledExtensionCount = uint32_t(extensions.size()),
                            .ppEnabledExtensionNames = extensions.data()};
  detail::check(vkCreateInstance(&info, nullptr, &shared_->instance), "vkCreateInstance", "Instance", desc.label);
  if (validation) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(shared_->instance, "vkCreateDebugUtilsMessengerEXT"));
    detail::check(create(shared_->instance, &messenger_info, nullptr, &shared_->messenger),
                  "vkCreateDebugUtilsMessengerEXT", "Instance", desc.label);
  }
}

std::vector<Adapter> Instance::enumerate_adapters() const {
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(shared_->instance, &count, nullptr);
  std::vector<VkPhysicalDevice> devices(count);
  vkEnumeratePhysicalDevices(shared_->instance, &count, devices.data());
  std::vector<Adapter> adapters;
  for (VkPhysicalDevice d : devices) {
    Adapter a(shared_, d);
    if (a.info().api_version >= VK_API_VERSION_1_3) adapters.push_back(std::move(a));
  }
  return adapters;
}

std::size_t process_validation_message_count() { return g_process_validation_messages.load(); }

Adapter Instance::request_adapter(const RequestAdapterOptions& options) const {
  std::vector<Adapter> adapters = enumerate_adapters();
  std::string wanted = options.name;
  if (const char* env = std::getenv("SPECULA_ADAPTER"); env && *env) wanted = env;
  if (!wanted.empty()) {
    std::string names;
    for (auto& a : adapters) {
      if (a.info().name.find(wanted) != std::string::npos) return a;
      names += (names.empty() ? "" : ", ") + a.info().name;
    }
    throw Error(ErrorKind::InvalidDescriptor, "Instance", "instance",
                fmt::format("no Vulkan 1.3 adapter named '{}' (available: {})", wanted, names));
  }
  if (adapters.empty())
    throw Error(ErrorKind::InvalidDescriptor, "Instance", "instance",
                "no Vulkan 1.3 device found (install mesa-vulkan-drivers for lavapipe)");
  std::stable_sort(adapters.begin(), adapters.end(), [&](const Adapter& a, const Adapter& b) {
    int ra = type_rank(a.info().device_type), rb = type_rank(b.info().device_type);
    if (options.power_preference == PowerPreference::LowPower) {
      // Integrated before discrete; the CPU device stays last.
      auto low = [](int r) { return r == 1 ? 0 : r == 0 ? 1 : r; };
      ra = low(ra);
      rb = low(rb);
    }
    return ra < rb;
  });
  return adapters.front();
}

std::vector<std::string> Instance::validation_messages() const {
  std::lock_guard lock(shared_->messages_mutex);
  return shared_->messages;
}

}  // namespace specula::gpu
