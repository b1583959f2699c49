specula_module(render
  SOURCES procedural_mesh.cpp mip_chain.cpp procedural_demo.cpp
  DEPS specula_gpu specula_core glm::glm)
