include(GoogleTest)

# specula_test(NAME SOURCES ... DEPS ... [LABELS ...] [TIMEOUT seconds, default 600]) builds one GoogleTest binary and registers
# each of its tests with ctest. Vulkan tests always run with the Khronos validation layer on
# (tests/gpu/gpu_test_fixture.h fails a test on any validation message).
function(specula_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main specula_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE SPECULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SPECULA_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(labels ${T_LABELS})
  if(NOT labels)
    set(labels unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${labels}" TIMEOUT ${T_TIMEOUT}
               ENVIRONMENT "SPECULA_VALIDATION=1;SPECULA_SHADER_DIR=${SPECULA_SHADER_DIR}")
endfunction()

# Helpers every test directory shares (tests/support): running the built `specula` (cli.h),
# reading files back (files.h) and checking a page in headless Chromium (headless_browser.h).
# The header-only frame_queries.h needs only the engine library of
# the test that includes it.
add_library(specula_test_support STATIC support/cli.cpp support/files.cpp support/headless_browser.cpp)
target_include_directories(specula_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(specula_test_support PRIVATE SPECULA_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(specula_test_support PUBLIC nlohmann_json::nlohmann_json PRIVATE specula_warnings)

foreach(module core gpu envmap ecs scene frame raytrace render atlas compress profile viewer tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

if(SPECULA_FUZZ)
  add_subdirectory(fuzz)
endif()
