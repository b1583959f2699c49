specula_test(test_raytrace
  SOURCES test_scenes.cpp lambert_test.cpp mirror_test.cpp bake_test.cpp texture_lod_test.cpp
          scene_update_test.cpp determinism_test.cpp cli_support.cpp cli_test.cpp parity_test.cpp
          probe_rules_test.cpp coherent_rays_test.cpp glossy_test.cpp
          packet_bake_test.cpp triangle_lanes_test.cpp
  DEPS specula_raytrace specula_test_support nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
# The CLI tests run the specula binary: build it first.
add_dependencies(test_raytrace specula)

# Projectors (names ProjectorParity*): raster vs trace on scenes/projector.json, anti-projection counts.
specula_test(test_projector_parity
  SOURCES projector_parity_test.cpp cli_support.cpp
  DEPS specula_raytrace specula_test_support nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
add_dependencies(test_projector_parity specula)

# The raytrace library's machine code: no fused multiply-add, though its AVX2 and AVX-512 packet
# kernels are compiled for instruction sets that have one, and no AVX instruction outside those
# kernels (packet_kernel_begin.h), so that the library runs on any x86-64 CPU.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_OBJDUMP)
  add_test(NAME RaytracePacketKernels.MachineCode
           COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP} -DLIBRARY=$<TARGET_FILE:specula_raytrace>
                   -P ${CMAKE_CURRENT_LIST_DIR}/check_packet_kernel_code.cmake)
  set_tests_properties(RaytracePacketKernels.MachineCode PROPERTIES LABELS unit)
endif()
