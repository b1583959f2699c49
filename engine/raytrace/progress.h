#pragma once
// Progress of a long command on stderr: "trace: 40%" lines at every 10%, from whichever worker
// thread completes the unit that crosses a step, in increasing order.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

namespace specula::raytrace {

class Progress {
 public:
  // `enabled` false makes it silent (library callers, benchmarks).
  Progress(std::string label, uint64_t total_units, bool enabled);
  void advance(uint64_t units = 1);
  void finish();

 private:
  std::string label_;
  uint64_t total_ = 1;
  bool enabled_ = true;
  std::atomic<uint64_t> done_{0};
  std::mutex print_mutex_;  // taken only when a step is crossed: lines come out in order
  uint64_t printed_step_ = 0;
};

}  // namespace specula::raytrace
