#pragma once
// Errors of the GPU layer are typed values thrown as exceptions. Every message names the kind of
// object, its label and the rule that was broken, e.g.
//   MissingVertexBuffer in RenderPass 'main': draw needs vertex buffer slot 1 (pipeline 'mesh')
// Validation happens before any Vulkan call, so an invalid call never reaches the driver.
#include <stdexcept>
#include <string>
#include <string_view>

namespace specula::gpu {

enum class ErrorKind {
  InvalidDescriptor,      // a descriptor field out of range or inconsistent
  MissingUsage,           // a buffer or texture used in a way its usage flags do not allow
  UnsupportedFormat,      // the adapter cannot use the format this way
  BindGroupMismatch,      // a bind group's entries do not match its layout
  IncompatibleBindGroup,  // bind group at index N does not match the pipeline layout
  MissingBindGroup,       // the pipeline needs a bind group at index N that is not set
  IncompatibleAttachments,// pipeline's target formats / view mask differ from the render pass's
  MissingPipeline,        // draw or dispatch before set_pipeline
  MissingVertexBuffer,    // the pipeline reads vertex buffer slot N and none is set
  MissingIndexBuffer,     // draw_indexed without set_index_buffer
  OutOfBounds,            // a copy, write, draw range or view outside the resource
  InvalidState,           // e.g. an encoder used after finish, a pass still open
  ShaderCompilation,      // GLSL failed to compile (message holds file:line: message lines)
  Vulkan,                 // the driver returned an error code
};

std::string_view to_string(ErrorKind kind);

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, std::string_view object_type, std::string_view label, std::string_view rule);
  ErrorKind kind() const { return kind_; }
  const std::string& label() const { return label_; }

 private:
  ErrorKind kind_;
  std::string label_;
};

}  // namespace specula::gpu
