specula_module(render
  SOURCES procedural_mesh.cpp mip_chain.cpp procedural_demo.cpp frame_data.cpp
          asset_cache.cpp animation_system.cpp world_transforms.cpp extract.cpp frustum.cpp sort_key.cpp
          draw_list.cpp frame_uniforms.cpp gpu_assets.cpp material_cache.cpp environment_texture.cpp
          forward_renderer.cpp scene_session.cpp projector_math.cpp
  DEPS specula_gpu specula_core specula_scene specula_envmap specula_ecs glm::glm)
