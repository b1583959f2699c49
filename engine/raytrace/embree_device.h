#pragma once
// One Embree device for the process's ray tracing, with errors turned into exceptions that name
// the failing call (Embree otherwise only records an error code that nobody reads).
#include <embree3/rtcore.h>

namespace specula::raytrace {

class EmbreeDevice {
 public:
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }

 private:
  RTCDevice device_ = nullptr;
};

// Throws std::runtime_error naming `what` when the device has a pending error.
void check_embree(RTCDevice device, const char* what);

}  // namespace specula::raytrace
