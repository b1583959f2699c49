#pragma once
// Runs work on exactly `threads` TBB worker threads (0: all hardware threads). Results never
// depend on the count: callers give every item its own output slot and its own random numbers.
#include <tbb/info.h>
#include <tbb/task_arena.h>

namespace specula::raytrace {

template <typename Work>
void run_on_threads(int threads, Work&& work) {
  // Already inside an arena of that size (a caller running bake after bake in one): stay in it.
  // A fresh arena per call gathers its workers anew each time, which cost a 2.6 ms bake ~15%.
  const int wanted = threads > 0 ? threads : tbb::info::default_concurrency();
  if (tbb::this_task_arena::current_thread_index() != tbb::task_arena::not_initialized &&
      tbb::this_task_arena::max_concurrency() == wanted) {
    work();
    return;
  }
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute(work);
}

}  // namespace specula::raytrace
