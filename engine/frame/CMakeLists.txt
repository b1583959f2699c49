# The frame, without a GPU or a tracer: scene file -> animated world -> extracted FrameData, the
# asset cache, the shading model, projector math, frustums, probe views and probe scheduling.
# engine/render and engine/raytrace both build on it and not on each other.
file(GLOB frame_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
specula_module(frame
  SOURCES ${frame_sources}
  DEPS specula_core specula_scene specula_envmap specula_ecs glm::glm)
