# scene_generator: writes the glTF assets of the bundled scenes (scenes/assets) with tinygltf.
# Regenerate with: build/<dir>/tools/scene_generator/scene_generator scenes/assets
add_executable(scene_generator main.cpp gltf_writer.cpp many_materials.cpp material_assets.cpp)
target_link_libraries(scene_generator PRIVATE specula_core TinyGLTF::TinyGLTF glm::glm fmt::fmt specula_warnings)
