#include "raytrace/embree_device.h"

#include <fmt/format.h>

#include <stdexcept>

namespace specula::raytrace {

EmbreeDevice::EmbreeDevice() {
  device_ = rtcNewDevice(nullptr);
  if (device_ == nullptr) throw std::runtime_error(fmt::format("rtcNewDevice failed (error {})", int(rtcGetDeviceError(nullptr))));
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

void check_embree(RTCDevice device, const char* what) {
  const RTCError error = rtcGetDeviceError(device);
  if (error != RTC_ERROR_NONE) throw std::runtime_error(fmt::format("Embree: {} failed (error {})", what, int(error)));
}

}  // namespace specula::raytrace
