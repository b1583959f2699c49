# specula_module(NAME SOURCES ... [DEPS ...]) builds engine/NAME as the static library
# specula_NAME (alias specula::NAME). Every module keeps one concept per file.
function(specula_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(specula_${name} STATIC ${M_SOURCES})
  add_library(specula::${name} ALIAS specula_${name})
  target_include_directories(specula_${name} PUBLIC ${PROJECT_SOURCE_DIR}/engine)
  target_link_libraries(specula_${name} PUBLIC ${M_DEPS} PRIVATE specula_warnings)
endfunction()

add_subdirectory(core)

# Modules that exist add themselves here as they land (envmap, ecs, scene, raytrace, render, ...).
foreach(module gpu envmap ecs scene frame raytrace render atlas compress profile viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
