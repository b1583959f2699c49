# engine/frame without a GPU (names ProbeSchedule*, ProjectorMath*): probe update scheduling over
# animated frames against each policy's definition, which probes a visible mirror reads;
# projector texture matrices, uv of known points, anti-projection modes; glTF face culling (FaceCulling*);
# the direct dual-paraboloid warp's error bound against warped edges (ParaboloidWarpBound*).
specula_test(test_frame
  SOURCES probe_schedule_test.cpp projector_math_test.cpp face_culling_test.cpp paraboloid_warp_test.cpp
  DEPS specula_frame fmt::fmt)

# The layers of docs/architecture.md, checked on the build itself: the frame links neither the GPU
# layer nor the tracer; the tracer (Embree ground truth) links no Vulkan, no glslang and not the
# renderer; the renderer does not link the tracer; compression links no GPU layer and no peer.
include(${CMAKE_CURRENT_LIST_DIR}/link_closure.cmake)
set(gpu_libraries "^Vulkan::" "^glslang::" "vulkan" "glslang" "SPIRV" "^specula_gpu$")
function(specula_layer_test target)
  specula_link_closure(${target} closure)
  list(JOIN closure "\n" closure_text)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/${target}_link_closure.txt)
  file(WRITE ${file} "${closure_text}\n")
  add_test(NAME Layering.${target}
           COMMAND ${CMAKE_COMMAND} -DCLOSURE_FILE=${file} "-DFORBIDDEN=${ARGN}"
                   -P ${CMAKE_CURRENT_LIST_DIR}/check_link_closure.cmake)
  set_tests_properties(Layering.${target} PROPERTIES LABELS unit)
endfunction()
specula_layer_test(specula_frame ${gpu_libraries} "^specula_render$" "^specula_raytrace$" "embree")
specula_layer_test(specula_raytrace ${gpu_libraries} "^specula_render$")
specula_layer_test(specula_render "^specula_raytrace$" "embree" "^specula_viewer$" "glfw" "IMGUI")
# The window system and the panel belong to engine/viewer alone: the GPU layer stays headless.
specula_layer_test(specula_gpu "^specula_viewer$" "glfw" "IMGUI")
# Block compression runs on the CPU alone and links none of its peers (libsquish, stb_dxt).
specula_layer_test(specula_compress ${gpu_libraries} "^specula_render$" "^specula_raytrace$" "embree" "squish"
                   "^specula_compress_peers$")
