// GLSL compute shaders compiled to SPIR-V at run time (static glslang), for kernels whose
// source depends on the scene (tracer/kernels/baked_kernel.h). Build-time kernels do not use it.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace aperture::vk {

/// The text of an #include "name", or nullopt when there is no such file.
using IncludeFn = std::function<std::optional<std::string>(const std::string& name)>;

/// A shader that glslang rejected; what() holds its log (file:line: message).
class GlslCompileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Compiles `source` (named `name` in messages) for Vulkan 1.2 / SPIR-V 1.5. `preamble` is
/// put before the first line (#defines). Throws GlslCompileError.
std::vector<uint32_t> CompileGlslCompute(const std::string& source, const std::string& name,
                                         const std::string& preamble, const IncludeFn& include);

}  // namespace aperture::vk
