# Every .cpp of engine/render is part of the module (one concept per file; new files join by
# being here).
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
specula_module(render
  SOURCES ${render_sources}
  DEPS specula_frame specula_atlas specula_compress specula_gpu specula_core specula_scene specula_envmap specula_ecs glm::glm
       meshoptimizer::meshoptimizer)
