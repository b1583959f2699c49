#pragma once
// Instance -> request_adapter -> Adapter (adapter.h) -> request_device -> Device + Queue.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu/adapter.h"

namespace specula::gpu {

namespace detail { struct InstanceShared; }

struct InstanceDescriptor {
  std::string label = "instance";
  // Enables VK_LAYER_KHRONOS_validation. Also switched on by SPECULA_VALIDATION=1 in the
  // environment (ctest sets it for every test). Creation fails if the layer is missing.
  bool validation = false;
  // Instance extensions besides the layer's own, e.g. VK_KHR_surface and the platform surface
  // extension a window system names (only `specula view` asks; headless is the default).
  std::vector<std::string> extensions;
};

enum class PowerPreference { HighPerformance, LowPower };

struct RequestAdapterOptions {
  PowerPreference power_preference = PowerPreference::HighPerformance;
  // Substring of the device name to pick, e.g. "llvmpipe"; SPECULA_ADAPTER=name overrides it.
  std::string name;
};

class Instance {
 public:
  explicit Instance(const InstanceDescriptor& desc = {});

  // Prefers a discrete GPU, then an integrated one, then any other (lavapipe, the CPU device).
  // Throws Error if no Vulkan 1.3 device exists or none matches the requested name.
  Adapter request_adapter(const RequestAdapterOptions& options = {}) const;
  std::vector<Adapter> enumerate_adapters() const;

  // Every validation warning or error reported since creation (tests assert this stays empty).
  std::vector<std::string> validation_messages() const;

  const std::shared_ptr<detail::InstanceShared>& shared() const { return shared_; }

 private:
  std::shared_ptr<detail::InstanceShared> shared_;
};

// Validation messages reported by every Instance of this process so far: the command line exits
// non-zero when any arrived, so tests that run `specula` with SPECULA_VALIDATION=1 fail on them.
std::size_t process_validation_message_count();

}  // namespace specula::gpu
