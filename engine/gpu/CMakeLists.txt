specula_module(gpu
  SOURCES
    error.cpp fault_injection.cpp format.cpp vk_convert.cpp vulkan_context.cpp layout_tracker.cpp
    instance.cpp adapter.cpp device.cpp device_binding.cpp device_pipeline.cpp resources.cpp
    shader_compiler.cpp multiview_emulation.cpp command_encoder.cpp pass_recording.cpp pass_state.cpp render_pass.cpp queue.cpp swapchain.cpp
  DEPS specula_core Vulkan::Vulkan fmt::fmt glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
target_compile_definitions(specula_gpu PRIVATE SPECULA_SHADER_DIR_DEFAULT="${SPECULA_SHADER_DIR}")
