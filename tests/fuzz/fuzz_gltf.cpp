// libFuzzer target: the glTF importer on .gltf JSON and .glb containers from memory (external
// URIs resolve into a directory that does not exist, so they fail as unreadable files).
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/error.h"
#include "scene/gltf_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    specula::scene::import_gltf_bytes(std::span(data, size), "fuzz.gltf", "/nonexistent/fuzz");
  } catch (const specula::InputError&) {
  }
  return 0;
}
