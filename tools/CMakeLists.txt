# The `specula` command line. Each subcommand lives in its own tools/specula/cmd_*.cpp file and
# registers itself with the registry (command_registry.h); adding a file adds a subcommand.
file(GLOB SPECULA_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/specula/cmd_*.cpp)
# evaluation_args.cpp: the options and run that `evaluate` and `report` share; probe_budget_options.cpp:
# the calibration options and choice output of `render` and `profile`.
add_executable(specula specula/main.cpp specula/command_registry.cpp specula/evaluation_args.cpp
                       specula/probe_budget_options.cpp ${SPECULA_COMMAND_SOURCES})
target_link_libraries(specula PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json specula_warnings)
foreach(module core gpu envmap ecs scene frame raytrace render atlas compress compress_peers profile viewer)
  if(TARGET specula_${module})
    target_link_libraries(specula PRIVATE specula_${module})
  endif()
endforeach()
# Bundled scenes (`specula demo`, bench-malloc) are read from the source tree, as shaders are, in a
# build tree; an installed `specula` reads its own copies (core/data_directory.h).
target_compile_definitions(specula PRIVATE SPECULA_SHADER_DIR_DEFAULT="${SPECULA_SHADER_DIR}"
                                           SPECULA_SCENE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}/scenes")
set_target_properties(specula PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# cmake --install: the binary, and under share/specula everything it reads at run time (the GLSL
# sources it compiles, the bundled scenes with their assets) and the marker that tells the binary
# it runs from an installed tree. The scenes' Debian-packaged assets (/usr/share/assimp,
# /usr/share/blender) are runtime dependencies, installed by tools/setup.sh.
install(TARGETS specula RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${SPECULA_SHADER_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/specula/shaders)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/specula/scenes)
file(WRITE ${PROJECT_BINARY_DIR}/specula-data
     "Specula ${PROJECT_VERSION}: the shaders and scenes that PREFIX/bin/specula reads at run time.\n")
install(FILES ${PROJECT_BINARY_DIR}/specula-data DESTINATION ${CMAKE_INSTALL_DATADIR}/specula)
