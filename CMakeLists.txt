cmake_minimum_required(VERSION 3.25)
project(Specula VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPECULA_WERROR "Treat warnings in Specula's own code as errors" ON)
option(SPECULA_FUZZ "Build the libFuzzer targets of tests/fuzz (the fuzz preset: clang, sanitizers)" OFF)

# All system dependencies (Debian 12 packages) are found in one place.
include(third_party/dependencies.cmake)

# Warnings apply to our own targets only, never to system headers.
add_library(specula_warnings INTERFACE)
target_compile_options(specula_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>  # GCC 12 false positive on std::string concatenation at -O3 (GCC bug 105329)
  $<$<BOOL:${SPECULA_WERROR}>:-Werror>)

# Where the GLSL sources live; the runtime compiler (engine/gpu/shader_compiler) reads them from here
# unless SPECULA_SHADER_DIR is set in the environment.
set(SPECULA_SHADER_DIR "${CMAKE_SOURCE_DIR}/shaders")

# `cmake --install` puts the binary in PREFIX/bin and the data it reads at run time in
# PREFIX/share/specula; the binary finds that folder from its own location (core/data_directory.h),
# so the path between the two is compiled in, never the prefix.
include(GNUInstallDirs)
file(RELATIVE_PATH SPECULA_DATA_FROM_BINDIR "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/specula")

enable_testing()
add_subdirectory(engine)
add_subdirectory(tools)
add_subdirectory(tests)
