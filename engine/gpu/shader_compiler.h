#pragma once
// GLSL -> SPIR-V with the glslang library. Sources live in shaders/ (or $SPECULA_SHADER_DIR);
// `#include "file.glsl"` resolves against the including file's folder, then the shader folder.
// Errors come back as one "file:line: message" line per problem.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "gpu/types.h"

namespace specula::gpu {

struct ShaderSource {
  ShaderStage stage = ShaderStage::None;
  std::filesystem::path path;  // relative paths resolve against shader_directory()
  std::string code;            // if non-empty, compiled instead of reading `path` (path names it)
  std::vector<std::pair<std::string, std::string>> defines;
};

// The folder holding the GLSL sources: $SPECULA_SHADER_DIR, else an installed tree's copy beside the
// executable, else the one the build was made from (core/data_directory.h).
std::filesystem::path shader_directory();

// Throws Error(ShaderCompilation) whose message lists every "file:line: message".
std::vector<uint32_t> compile_glsl(const ShaderSource& source);

}  // namespace specula::gpu
