#include "gpu/shader_compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <fmt/format.h>

#include <cstdlib>
#include <fstream>
#include <mutex>
#include <cstring>
#include <sstream>

#include "core/data_directory.h"
#include "gpu/error.h"

#ifndef SPECULA_SHADER_DIR_DEFAULT
#define SPECULA_SHADER_DIR_DEFAULT "shaders"
#endif

namespace specula::gpu {
namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Resolves #include "x" against the including file's folder, then the shader folder.
class Includer : public glslang::TShader::Includer {
 public:
  IncludeResult* includeLocal(const char* header, const char* includer, size_t depth) override {
    std::filesystem::path base = std::filesystem::path(includer).parent_path();
    if (auto* r = try_open(base / header)) return r;
    return includeSystem(header, includer, depth);
  }
  IncludeResult* includeSystem(const char* header, const char*, size_t) override {
    return try_open(shader_directory() / header);
  }
  void releaseInclude(IncludeResult* result) override {
    if (!result) return;
    delete static_cast<std::string*>(result->userData);
    delete result;
  }

 private:
  IncludeResult* try_open(const std::filesystem::path& path) {
    if (!std::filesystem::is_regular_file(path)) return nullptr;
    auto* content = new std::string(read_file(path));
    return new IncludeResult(path.string(), content->data(), content->size(), content);
  }
};

// glslang writes "ERROR: file:line: message"; we keep "file:line: message".
std::string reformat_log(const std::string& log) {
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line)) {
    for (const char* prefix : {"ERROR: ", "WARNING: "})
      if (line.rfind(prefix, 0) == 0) line.erase(0, std::strlen(prefix));
    if (line.empty() || line.find("compilation errors") != std::string::npos) continue;  // summary line
    out += line + "\n";
  }
  if (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

EShLanguage to_language(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::Vertex: return EShLangVertex;
    case ShaderStage::Fragment: return EShLangFragment;
    default: return EShLangCompute;
  }
}

std::once_flag g_glslang_init;

}  // namespace

std::filesystem::path shader_directory() {
  if (const char* env = std::getenv("SPECULA_SHADER_DIR"); env && *env) return env;
  return data_directory("shaders", SPECULA_SHADER_DIR_DEFAULT);
}

std::vector<uint32_t> compile_glsl(const ShaderSource& source) {
  std::call_once(g_glslang_init, [] { glslang::InitializeProcess(); });
  const std::filesystem::path path = source.path.is_absolute() ? source.path : shader_directory() / source.path;
  const std::string label = source.path.string();
  std::string code = source.code.empty() ? read_file(path) : source.code;
  if (code.empty())
    throw Error(ErrorKind::ShaderCompilation, "ShaderModule", label,
                fmt::format("{}: cannot read shader source", path.string()));
  if (source.stage == ShaderStage::None)
    throw Error(ErrorKind::InvalidDescriptor, "ShaderModule", label, "no shader stage given");

  // As glslangValidator does: #include is always available.
  std::string preamble = "#extension GL_GOOGLE_include_directive : require\n";
  for (const auto& [name, value] : source.defines) preamble += fmt::format("#define {} {}\n", name, value);

  const EShLanguage lang = to_language(source.stage);
  glslang::TShader shader(lang);
  const char* text = code.c_str();
  const std::string name = path.string();
  const char* names[] = {name.c_str()};
  const int lengths[] = {int(code.size())};
  shader.setStringsWithLengthsAndNames(&text, lengths, names, 1);
  shader.setPreamble(preamble.c_str());
  shader.setEnvInput(glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_2);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_5);
  shader.setEntryPoint("main");
  Includer includer;
  const auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
  if (!shader.parse(GetDefaultResources(), 460, false, messages, includer))
    throw Error(ErrorKind::ShaderCompilation, "ShaderModule", label, "\n" + reformat_log(shader.getInfoLog()));
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages))
    throw Error(ErrorKind::ShaderCompilation, "ShaderModule", label, "\n" + reformat_log(program.getInfoLog()));
  std::vector<uint32_t> spirv;
  glslang::SpvOptions options;
  options.validate = false;
  glslang::GlslangToSpv(*program.getIntermediate(lang), spirv, &options);
  return spirv;
}

}  // namespace specula::gpu
