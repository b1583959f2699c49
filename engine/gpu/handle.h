#pragma once
// Every GPU object is a reference-counted handle to a State that owns the Vulkan objects. Copies
// share the object; it is destroyed when the last handle and the last in-flight submission that
// uses it are gone (the queue retains the States a command buffer uses).
#include <memory>
#include <utility>

namespace specula::gpu {

template <typename StateT>
class Handle {
 public:
  using State = StateT;
  Handle() = default;
  explicit Handle(std::shared_ptr<StateT> state) : state_(std::move(state)) {}

  explicit operator bool() const { return bool(state_); }
  const std::shared_ptr<StateT>& state() const { return state_; }
  friend bool operator==(const Handle& a, const Handle& b) { return a.state_ == b.state_; }

 protected:
  std::shared_ptr<StateT> state_;
};

}  // namespace specula::gpu
