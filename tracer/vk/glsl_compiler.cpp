#include "tracer/vk/glsl_compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <memory>
#include <mutex>

namespace aperture::vk {

namespace {

// Serves #include "..." from the caller's function; the result owns its text.
class Includer : public glslang::TShader::Includer {
public:
    explicit Includer(const IncludeFn& include) : include_(include) {}

    IncludeResult* includeLocal(const char* headerName, const char* /*includerName*/,
                                size_t /*depth*/) override {
        std::optional<std::string> text = include_(headerName);
        if (!text)
            return nullptr;  // glslang reports the missing file with its location
        auto* owned = new std::string(std::move(*text));
        return new IncludeResult(headerName, owned->data(), owned->size(), owned);
    }
    IncludeResult* includeSystem(const char* headerName, const char* includerName,
                                 size_t depth) override {
        return includeLocal(headerName, includerName, depth);
    }
    void releaseInclude(IncludeResult* result) override {
        if (!result)
            return;
        delete static_cast<std::string*>(result->userData);
        delete result;
    }

private:
    const IncludeFn& include_;
};

void InitializeOnce() {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
}

}  // namespace

std::vector<uint32_t> CompileGlslCompute(const std::string& source, const std::string& name,
                                         const std::string& preamble, const IncludeFn& include) {
    InitializeOnce();
    glslang::TShader shader(EShLangCompute);
    const char* text = source.c_str();
    const int length = int(source.size());
    const char* fileName = name.c_str();
    shader.setStringsWithLengthsAndNames(&text, &length, &fileName, 1);
    shader.setPreamble(preamble.c_str());
    shader.setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_2);
    shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_5);
    const auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    Includer includer(include);
    if (!shader.parse(GetDefaultResources(), 460, false, messages, includer)) {
        throw GlslCompileError(name + ": GLSL compilation failed:\n" + shader.getInfoLog());
    }
    glslang::TProgram program;
    program.addShader(&shader);
    if (!program.link(messages)) {
        throw GlslCompileError(name + ": GLSL link failed:\n" + program.getInfoLog());
    }
    std::vector<uint32_t> spirv;
    glslang::SpvOptions options;
    options.validate = true;
    glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), spirv, &options);
    if (spirv.empty())
        throw GlslCompileError(name + ": glslang produced no SPIR-V");
    return spirv;
}

}  // namespace aperture::vk
