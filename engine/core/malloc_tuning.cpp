#include "core/malloc_tuning.h"

#include <malloc.h>

#include <cstdlib>
#include <cstring>

namespace specula {
namespace {

// Blocks below 32 MiB come from the heap instead of a fresh mmap (a 1024^2 RGBA32F target is 16 MiB).
constexpr int kMmapThreshold = 32 << 20;
// Never hand freed heap memory back to the OS below 1 GiB of free top: the next frame reuses it.
constexpr int kTrimThreshold = 1 << 30;
// One arena for all threads. Extra arenas are created per driver thread and, unlike the main
// arena, shrink by munmap as soon as their top is free; this is the "occasional 2.5x slow mode"
// that mmap_threshold and trim_threshold alone do not remove.
constexpr int kArenaMax = 1;

MallocTuning tune() {
  MallocTuning t;
  const char* env = std::getenv("SPECULA_MALLOC_TUNING");
  if (env && std::strcmp(env, "0") == 0) {
    t.description = "glibc defaults (SPECULA_MALLOC_TUNING=0)";
    return t;
  }
  // mallopt with M_MMAP_THRESHOLD also switches off glibc's dynamic threshold, which would
  // otherwise move the threshold back down after the first large free.
  const bool ok = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1 && mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1 &&
                  mallopt(M_ARENA_MAX, kArenaMax) == 1;
  t.applied = ok;
  t.description = ok ? "mallopt: mmap_threshold=32MiB trim_threshold=1GiB arena_max=1"
                     : "mallopt failed; glibc defaults in effect";
  return t;
}

// Runs before main(): static initialization happens on the main thread before any driver thread.
[[maybe_unused]] const MallocTuning& g_applied_at_startup = apply_malloc_tuning();

}  // namespace

const MallocTuning& apply_malloc_tuning() {
  static const MallocTuning t = tune();
  return t;
}

}  // namespace specula
