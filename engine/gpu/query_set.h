#pragma once
#include <vulkan/vulkan.h>

#include <memory>
#include <string>
#include <vector>

#include "gpu/handle.h"

namespace specula::gpu {

namespace detail { struct DeviceShared; }

enum class QueryType { Timestamp };

struct QuerySetDescriptor {
  std::string label = "query set";
  QueryType type = QueryType::Timestamp;
  uint32_t count = 0;
};

struct QuerySetState {
  std::shared_ptr<detail::DeviceShared> device;
  QuerySetDescriptor desc;
  VkQueryPool pool = VK_NULL_HANDLE;
  uint64_t last_use = 0;
  ~QuerySetState();
};

class QuerySet : public Handle<QuerySetState> {
 public:
  using Handle::Handle;
  // Waits for the submitted work that writes the queries; returns nanoseconds (timestamp period
  // applied). A query never written reads as 0.
  std::vector<uint64_t> read_timestamps_ns() const;
  uint32_t count() const { return state_->desc.count; }
};

}  // namespace specula::gpu
