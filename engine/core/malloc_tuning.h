#pragma once
// lavapipe allocates and frees large blocks every frame (rasterizer bins, JIT scratch). With glibc's
// defaults each such block is a fresh mmap that the kernel faults in page by page and munmaps again,
// and its worker threads each get their own arena that is trimmed back to the OS: 2.5-3.7x slower
// frames (docs/lavapipe.md). The fix is applied inside the program so that users need no
// GLIBC_TUNABLES: see malloc_tuning.cpp for what is set and tools/specula/cmd_bench_malloc.cpp for
// the benchmark that measures it.
#include <string>

namespace specula {

struct MallocTuning {
  bool applied = false;      // false when SPECULA_MALLOC_TUNING=0 asked for glibc's defaults
  std::string description;   // what was set, for reports
};

// Applies the tuning once (idempotent). It runs automatically before main() through a static
// initializer in the core library, i.e. before any Vulkan driver thread exists, which is what
// makes M_ARENA_MAX effective.
const MallocTuning& apply_malloc_tuning();

}  // namespace specula
