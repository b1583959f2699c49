#include "gpu/error.h"

#include <fmt/format.h>

namespace specula::gpu {

std::string_view to_string(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::InvalidDescriptor: return "InvalidDescriptor";
    case ErrorKind::MissingUsage: return "MissingUsage";
    case ErrorKind::UnsupportedFormat: return "UnsupportedFormat";
    case ErrorKind::BindGroupMismatch: return "BindGroupMismatch";
    case ErrorKind::IncompatibleBindGroup: return "IncompatibleBindGroup";
    case ErrorKind::MissingBindGroup: return "MissingBindGroup";
    case ErrorKind::IncompatibleAttachments: return "IncompatibleAttachments";
    case ErrorKind::MissingPipeline: return "MissingPipeline";
    case ErrorKind::MissingVertexBuffer: return "MissingVertexBuffer";
    case ErrorKind::MissingIndexBuffer: return "MissingIndexBuffer";
    case ErrorKind::OutOfBounds: return "OutOfBounds";
    case ErrorKind::InvalidState: return "InvalidState";
    case ErrorKind::ShaderCompilation: return "ShaderCompilation";
    case ErrorKind::Vulkan: return "Vulkan";
  }
  return "Unknown";
}

Error::Error(ErrorKind kind, std::string_view object_type, std::string_view label, std::string_view rule)
    : std::runtime_error(fmt::format("{} in {} '{}': {}", to_string(kind), object_type, label, rule)),
      kind_(kind),
      label_(label) {}

}  // namespace specula::gpu
