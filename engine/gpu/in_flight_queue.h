#pragma once
// The device's submissions still running, oldest first (DeviceShared::in_flight). A std::deque
// would allocate a new block every few submissions and free one as many complete, so a steady
// frame's allocation count would depend on where in a block its submissions fall; this queue keeps
// its storage, so steady frames allocate nothing here (tests/render/record_allocation_test.cpp).
#include <cstddef>
#include <utility>
#include <vector>

namespace specula::gpu::detail {

template <typename T>
class InFlightQueue {
 public:
  bool empty() const { return head_ == items_.size(); }
  T& front() { return items_[head_]; }
  T& back() { return items_.back(); }

  void push_back(T item) {
    // Completed entries at the front are reclaimed once they are half the storage: each move is
    // paid for by a pop, and the vector's capacity stays.
    if (head_ > 0 && head_ * 2 >= items_.size()) {
      items_.erase(items_.begin(), items_.begin() + std::ptrdiff_t(head_));
      head_ = 0;
    }
    items_.push_back(std::move(item));
  }

  // Releases the oldest entry's contents at once (its resources may be freed now).
  void pop_front() {
    items_[head_] = T{};
    if (++head_ == items_.size()) clear();
  }

  void clear() {
    items_.clear();
    head_ = 0;
  }

 private:
  std::vector<T> items_;
  size_t head_ = 0;  // items_[0, head_) are popped
};

}  // namespace specula::gpu::detail
