// The packet kernels sixteen lanes per instruction (a whole packet in one pass), for CPUs with
// AVX-512F (chosen at run time by packet_kernels.cpp; the build flags stay the baseline's).
#if defined(__x86_64__)
#define SPECULA_PACKET_KERNEL_WIDTH 16
#define SPECULA_PACKET_KERNEL_NAMESPACE avx512
#define SPECULA_PACKET_KERNEL_TARGET "avx512f"
#include "raytrace/packet_kernel_begin.h"
#include "raytrace/packet_shading_kernel.h"
#include "raytrace/texture_lanes_kernel.h"
#include "raytrace/triangle_lanes_kernel.h"
#include "raytrace/packet_kernel_end.h"
#endif
