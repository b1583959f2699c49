// The packet kernels eight lanes per instruction, for CPUs with AVX2 (chosen at run time by
// packet_kernels.cpp; the build flags stay the baseline's).
#if defined(__x86_64__)
#define SPECULA_PACKET_KERNEL_WIDTH 8
#define SPECULA_PACKET_KERNEL_NAMESPACE avx2
#define SPECULA_PACKET_KERNEL_TARGET "avx2"
#include "raytrace/packet_kernel_begin.h"
#include "raytrace/packet_shading_kernel.h"
#include "raytrace/texture_lanes_kernel.h"
#include "raytrace/triangle_lanes_kernel.h"
#include "raytrace/packet_kernel_end.h"
#endif
