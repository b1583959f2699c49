specula_module(raytrace
  SOURCES embree_device.cpp trace_scene.cpp texture_sampler.cpp texture_cache.cpp ray_footprint.cpp lambert.cpp
          environment_radiance.cpp surface_hit.cpp tracer.cpp camera_rays.cpp trace_image.cpp
          bake_probe.cpp bake_all.cpp progress.cpp frame_tracer.cpp throughput.cpp
          reflective_mask.cpp packet_shading.cpp packet_kernels.cpp
          packet_kernels_lanes4.cpp packet_kernels_avx2.cpp packet_kernels_avx512.cpp triangle_lanes.cpp
  DEPS specula_frame specula_envmap specula_scene specula_core embree TBB::tbb glm::glm fmt::fmt)
# Packet shading (packet_shading.h) equals shade_surface to the bit only if neither fuses a
# multiply and an add the other does not: with FMA in the target flags GCC would contract each
# side its own way, and the AVX-512F kernel's target has FMA (RaytracePacketKernels.MachineCode,
# tests/raytrace, checks the built library).
target_compile_options(specula_raytrace PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
