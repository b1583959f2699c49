#pragma once
// Runs work on exactly `threads` TBB worker threads (0: all hardware threads). Results never
// depend on the count: callers give every item its own output slot and its own random numbers.
#include <tbb/task_arena.h>

namespace specula::raytrace {

template <typename Work>
void run_on_threads(int threads, Work&& work) {
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute(work);
}

}  // namespace specula::raytrace
