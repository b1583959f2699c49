// The packet kernels four lanes per instruction, for the baseline instruction set: SSE2 on x86-64
// (every such machine has it), the compiler's generic vectors elsewhere.
#define SPECULA_PACKET_KERNEL_WIDTH 4
#define SPECULA_PACKET_KERNEL_NAMESPACE lanes4
#include "raytrace/packet_kernel_begin.h"
#include "raytrace/packet_shading_kernel.h"
#include "raytrace/texture_lanes_kernel.h"
#include "raytrace/triangle_lanes_kernel.h"
#include "raytrace/packet_kernel_end.h"
