# engine/viewer without a window (camera controllers, the --input format) and `specula view`
# under Xvfb with lavapipe and the validation layer (skipped only when xvfb-run is missing).
specula_test(test_viewer
  SOURCES camera_controller_test.cpp input_script_test.cpp probe_edits_test.cpp
  DEPS specula_viewer specula_core)
specula_test(test_view_cli
  SOURCES view_cli_test.cpp view_probe_test.cpp view_textures_test.cpp view_support.cpp
  DEPS specula_core specula_test_support OpenImageIO::OpenImageIO)
add_dependencies(test_view_cli specula)
