#include "tracer/vk/spirv_file.h"

#include <cstring>
#include <fstream>
#include <iterator>

namespace aperture::vk {

std::vector<uint32_t> ReadSpirvFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return {};
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < 20 || bytes.size() % 4 != 0)
        return {};
    std::vector<uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    if (words[0] != 0x07230203u)
        return {};
    return words;
}

}  // namespace aperture::vk
