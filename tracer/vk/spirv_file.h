// SPIR-V read from a file (a kernel cache entry, a kernel compiled outside the project).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace aperture::vk {

/// The file's words; empty when it is missing, shorter than a SPIR-V header, not a whole
/// number of words or without SPIR-V's magic number (a damaged cache entry reads as none).
std::vector<uint32_t> ReadSpirvFile(const std::filesystem::path& path);

}  // namespace aperture::vk
