# engine/scene: scene data, JSON scene files and glTF import (docs/gltf-import.md).
specula_module(scene
  SOURCES
    gltf_accessor.cpp
    gltf_geometry.cpp
    gltf_images.cpp
    gltf_import.cpp
    gltf_json_check.cpp
    gltf_json_fields.cpp
    gltf_materials.cpp
    gltf_model.cpp
    gltf_nodes.cpp
    gltf_resources_check.cpp
    gltf_source.cpp
    gltf_stats.cpp
  DEPS specula_core TinyGLTF::TinyGLTF glm::glm fmt::fmt nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
