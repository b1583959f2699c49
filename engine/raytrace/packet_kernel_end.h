// The end of the packet kernels begun by packet_kernel_begin.h: the instruction set the kernels
// were compiled for ends here.
//
// No include guard: one inclusion per translation unit, by packet_kernels_*.cpp.
#if defined(SPECULA_PACKET_KERNEL_TARGET)
#if defined(__clang__)
SPECULA_PACKET_KERNEL_PRAGMA(clang attribute pop)
#else
SPECULA_PACKET_KERNEL_PRAGMA(GCC pop_options)
#endif
#endif
#undef SPECULA_PACKET_KERNEL_BEGIN
#undef SPECULA_PACKET_KERNEL_PRAGMA
