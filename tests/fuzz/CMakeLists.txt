# libFuzzer targets (names Fuzz.*, label fuzz), built by the "fuzz" preset only: clang with ASan
# and UBSan, and coverage from -fsanitize=fuzzer-no-link on every target of that build. Each runs
# SPECULA_FUZZ_SECONDS on a corpus seeded from the tests' data, assimp-testmodels and the bundled
# assets (whose lamps.gltf and emissive.gltf carry KHR_lights_punctual, emissive strength and
# normalized COLOR_0, which assimp-testmodels lacks; docs/robustness.md). A finding becomes a regression test in the module it concerns.
set(SPECULA_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs under ctest")
set(gltf_seeds "/usr/share/assimp/models/glTF2 ${PROJECT_SOURCE_DIR}/tests/scene/data ${PROJECT_SOURCE_DIR}/scenes/assets")

function(specula_fuzz_target name)
  cmake_parse_arguments(F "" "SEEDS" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_DEPS} specula_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME Fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}> -DCORPUS=${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}
                   -DARTIFACTS=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name} -DSEEDS=${F_SEEDS}
                   -DSECONDS=${SPECULA_FUZZ_SECONDS} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(Fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600
                       ENVIRONMENT "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp;ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer")
endfunction()

specula_fuzz_target(fuzz_scene_file DEPS specula_scene
                    SEEDS "${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/tests/scene/data")
specula_fuzz_target(fuzz_gltf DEPS specula_scene SEEDS "${gltf_seeds}")
specula_fuzz_target(fuzz_gltf_image DEPS specula_scene SEEDS "/usr/share/assimp/models/glTF2")

# DDS seeds: no Debian package ships DDS files, so tests/fuzz/seeds/dds holds four 8x8 files with
# mips (BC1, BC3, BC4, BC5, DX10 header) written by `specula compress` from an oiiotool checker.
specula_fuzz_target(fuzz_dds DEPS specula_compress SEEDS "${PROJECT_SOURCE_DIR}/tests/fuzz/seeds/dds")

add_custom_target(fuzz_targets DEPENDS fuzz_scene_file fuzz_gltf fuzz_gltf_image fuzz_dds)
