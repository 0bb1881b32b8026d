// `aperture version`: what a bug report needs: version, commit, build type, compiler, the
// Vulkan loader and the devices it sees.
#pragma once

#include <string>
#include <vector>

namespace aperture {

int VersionMain(const std::vector<std::string>& args);

}  // namespace aperture
