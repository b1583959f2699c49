# The interactive viewer behind `specula view`: a GLFW window presenting through engine/gpu's
# swapchain, the camera controllers, scripted input, hot reload, and the Dear ImGui panel drawn
# by our own ImGui renderer on engine/gpu, its probe controls (edits as frame::ProbeOverride,
# budgets chosen through engine/profile, traced probes). Nothing below engine/viewer includes it.
specula_module(viewer
  SOURCES window.cpp present_pass.cpp imgui_renderer.cpp camera_controller.cpp input_script.cpp
          scene_source.cpp probe_edits.cpp probe_methods.cpp probe_panel.cpp box_overlay.cpp cube_faces.cpp
          viewer_panel.cpp viewer_app.cpp
  DEPS specula_core specula_gpu specula_frame specula_render specula_profile glfw PkgConfig::IMGUI fmt::fmt)
