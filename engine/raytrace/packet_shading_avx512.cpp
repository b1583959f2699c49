// The packet kernel sixteen lanes per instruction (a whole packet in one pass), for CPUs with
// AVX-512F (chosen at run time by packet_shading.cpp; the build flags stay the baseline's).
#if defined(__x86_64__)
#define SPECULA_PACKET_KERNEL_WIDTH 16
#define SPECULA_PACKET_KERNEL_NAMESPACE avx512
#define SPECULA_PACKET_KERNEL_TARGET "avx512f"
#include "raytrace/packet_shading_kernel.h"
#endif
