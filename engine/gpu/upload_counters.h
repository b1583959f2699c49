#pragma once
// How many bytes the CPU has given the GPU, for tests and tools that check what an update
// uploads (the live atlas: render/texture_atlas.h). Counted over the whole process, every device.
#include <cstdint>

namespace specula::gpu {

// Bytes passed to Queue::write_texture so far (the data past the layout's offset: texels and any
// row padding the caller gave).
uint64_t texture_bytes_written();

}  // namespace specula::gpu
