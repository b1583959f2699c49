// GLSL compilation with glslang: #include resolution and "file:line: message" errors.
#include <gtest/gtest.h>

#include "gpu/error.h"
#include "gpu/shader_compiler.h"

namespace specula::gpu {
namespace {

TEST(ShaderCompilerTest, ResolvesIncludesFromTheShaderDirectory) {
  std::vector<uint32_t> spirv = compile_glsl({.stage = ShaderStage::Vertex, .path = "common/fullscreen.vert"});
  ASSERT_GT(spirv.size(), 5u);
  EXPECT_EQ(spirv[0], 0x07230203u);  // SPIR-V magic number
}

TEST(ShaderCompilerTest, ReportsFileAndLineOfAnError) {
  const char* code = "#version 460\nvoid main() {\n  float x = not_declared;\n}\n";
  try {
    compile_glsl({.stage = ShaderStage::Compute, .path = "broken.comp", .code = code});
    FAIL() << "expected a compile error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::ShaderCompilation);
    const std::string msg = e.what();
    EXPECT_NE(msg.find("broken.comp:3: 'not_declared' : undeclared identifier"), std::string::npos) << msg;
  }
}

TEST(ShaderCompilerTest, ReportsTheIncludedFileWhereTheErrorIs) {
  const std::string path = std::string(SPECULA_SOURCE_DIR) + "/tests/gpu/data/uses_broken_include.frag";
  try {
    compile_glsl({.stage = ShaderStage::Fragment, .path = path});
    FAIL() << "expected a compile error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("broken_include.glsl:2: 'undeclared_value'"), std::string::npos) << msg;
  }
}

TEST(ShaderCompilerTest, MissingFileIsAnError) {
  EXPECT_THROW(compile_glsl({.stage = ShaderStage::Vertex, .path = "does/not/exist.vert"}), Error);
}

}  // namespace
}  // namespace specula::gpu
