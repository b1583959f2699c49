#!/usr/bin/env bash
# One-step setup for a fresh Debian 12 machine (run as root). Idempotent: packages are installed
# only when missing and the build is incremental.
#
#   bash tools/setup.sh demo   # install, build (release) and render scenes/cornell-mirror.json to out/demo.png
#   bash tools/setup.sh test   # install, build (release) and run every test with ctest -j2, then
#                              # the fuzz targets for 30 s each (build/fuzz, clang + sanitizers)
#   bash tools/setup.sh image  # only install what `demo` needs, build nothing (the Containerfile)
#
# SPECULA_PRESET=debug|asan-ubsan picks another CMake preset (default: release).
set -euo pipefail
mode=${1:-}
cd "$(dirname "$0")/.."

# Build tools, libraries (see third_party/NOTICE.md), the lavapipe driver and validation layer.
packages=(
  cmake ninja-build g++ pkg-config git
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-dev glslang-tools spirv-tools
  libglm-dev libembree-dev libopenimageio-dev openimageio-tools libtinygltf-dev
  nlohmann-json3-dev libtbb-dev libcli11-dev libfmt-dev libgtest-dev libbenchmark-dev libstb-dev
  # libsquish-dev: a peer of engine/compress (bench-compress, tests), as stb_dxt from libstb-dev.
  libsquish-dev
  # libnvtt-dev: NVIDIA Texture Tools 2, a third peer of engine/compress (bench-compress).
  libnvtt-dev
  # libmeshoptimizer-dev: the simplifier behind probe passes' levels of detail (engine/render/mesh_lods.h).
  libmeshoptimizer-dev
  # gnuplot draws the speed-against-accuracy charts (engine/profile runs it as a child process;
  # nothing links it); -nox: the PNG (cairo) and SVG terminals without X11.
  gnuplot-nox
  # `specula view`: GLFW for the window and its Vulkan surface, Dear ImGui for the panel; Xvfb
  # (with xauth, which xvfb-run needs) runs the viewer's tests without a screen.
  libglfw3-dev libimgui-dev xvfb xauth
)
# The fuzz preset (tests/fuzz): clang with its sanitizer and libFuzzer runtimes; llvm-14 for
# llvm-symbolizer, which names the functions in a finding's stack.
fuzz_packages=(clang-14 libclang-rt-14-dev libfuzzer-14-dev llvm-14)
# Real data: glTF sample and broken files; CC0 HDR environments and matcaps. The bundled scenes
# read blender-data's environments (cornell-mirror's window) and assimp-testmodels (gallery).
data_packages=(assimp-testmodels blender-data)
# Headless Chromium opens the page `specula report` writes in its test (tests/profile/report_test.cpp:
# no console error, every image decoded) and takes its screenshot; nothing links it.
browser_packages=(chromium)

case "$mode" in
  demo | image) packages+=("${data_packages[@]}") ;;
  test) packages+=("${data_packages[@]}" "${fuzz_packages[@]}" "${browser_packages[@]}") ;;
  *) echo "usage: bash tools/setup.sh demo|test|image" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

[[ "$mode" == image ]] && exit 0

preset=${SPECULA_PRESET:-release}
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"

case "$mode" in
  demo)
    mkdir -p out
    "build/$preset/specula" render scenes/cornell-mirror.json -o out/demo.png
    echo "setup: wrote out/demo.png (scenes/cornell-mirror.json; 'build/$preset/specula demo' renders scenes/demo.json)"
    ;;
  test)
    ctest --preset "$preset" -j2
    # Then every libFuzzer target for 30 s under ASan and UBSan (SPECULA_FUZZ_SECONDS=0 skips them),
    # two at a time: each fuzzer is one process on one core, so -j2 halves the wall time, not the fuzzing.
    fuzz_seconds=${SPECULA_FUZZ_SECONDS:-30}
    if ((fuzz_seconds > 0)); then
      cmake --preset fuzz -DSPECULA_FUZZ_SECONDS="$fuzz_seconds" >/dev/null
      cmake --build --preset fuzz
      ctest --preset fuzz -j2
    fi
    ;;
esac
