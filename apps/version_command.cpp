#include "apps/version_command.h"

#include <cstdio>
#include <exception>

#include "apps/option_table.h"
#include "apps/version_info.h"  // generated at build time: APERTURE_COMMIT
#include "tracer/vk/context.h"

namespace aperture {

namespace {

std::string Compiler() {
#if defined(__clang__)
    return "clang " __clang_version__;
#elif defined(__GNUC__)
    return "gcc " __VERSION__;
#else
    return "unknown";
#endif
}

}  // namespace

int VersionMain(const std::vector<std::string>& args) {
    if (WantsHelp(args)) {
        std::printf("usage: aperture version\n");
        return 0;
    }
    ParseArguments({}, args, nullptr);  // no options: anything given is an error
    std::printf("aperture %s\ncommit: %s\nbuild: %s\ncompiler: %s\n", APERTURE_VERSION,
                APERTURE_COMMIT, APERTURE_BUILD_TYPE, Compiler().c_str());
    // The loader and devices are facts of this machine, not of the build: a missing loader is
    // reported, not an error of `version`.
    try {
        std::printf("vulkan loader: %s\n", vk::LoaderVersion().c_str());
        const std::vector<vk::DeviceInfo> devices = vk::ListDevices();
        std::printf("devices:%s\n", devices.empty() ? " none" : "");
        for (const vk::DeviceInfo& d : devices)
            std::printf("  %s\n", d.Describe().c_str());
    } catch (const std::exception& e) {
        std::printf("vulkan loader: none (%s)\n", e.what());
    }
    return 0;
}

}  // namespace aperture
