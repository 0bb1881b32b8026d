#include "tracer/viewer/glfw_library.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace aperture::viewer {

namespace {

GlfwApi Open() {
    // Never closed: GLFW keeps X11 state alive until exit, and dlclose would unmap it.
    void* lib = dlopen("libglfw.so.3", RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        throw std::runtime_error(
            "aperture view needs GLFW 3.3 (libglfw.so.3; Debian: apt-get install libglfw3): " +
            std::string(dlerror()));
    }
    GlfwApi api;
#define APERTURE_GLFW_LOAD(name)                                        \
    api.name = reinterpret_cast<decltype(api.name)>(dlsym(lib, #name)); \
    if (!api.name)                                                      \
        throw std::runtime_error("libglfw.so.3 lacks " #name ": GLFW 3.3 is needed");
    APERTURE_GLFW_FUNCTIONS(APERTURE_GLFW_LOAD)
#undef APERTURE_GLFW_LOAD
    return api;
}

}  // namespace

const GlfwApi& LoadGlfw() {
    static const GlfwApi api = Open();
    return api;
}

}  // namespace aperture::viewer
