# The interactive viewer behind `specula view`: a GLFW window presenting through engine/gpu's
# swapchain, the camera controllers, scripted input, hot reload, and the Dear ImGui panel drawn
# by our own ImGui renderer on engine/gpu. Nothing below engine/viewer includes it.
specula_module(viewer
  SOURCES window.cpp present_pass.cpp imgui_renderer.cpp camera_controller.cpp input_script.cpp
          scene_source.cpp viewer_panel.cpp viewer_app.cpp
  DEPS specula_core specula_gpu specula_frame specula_render glfw PkgConfig::IMGUI fmt::fmt)
