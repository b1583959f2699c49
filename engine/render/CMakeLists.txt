specula_module(render
  SOURCES procedural_mesh.cpp mip_chain.cpp procedural_demo.cpp frame_data.cpp
  DEPS specula_gpu specula_core specula_scene specula_envmap glm::glm)
