// GLFW opened at run time (dlopen of Debian's libglfw.so.3), as volk opens Vulkan: the
// `aperture` binary then needs no X11 libraries to render, so it still travels to the GPU
// machine as it is, and only `aperture view` asks for a window system.
#pragma once

#include <volk.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace aperture::viewer {

/// The GLFW 3.3 entry points the viewer calls, filled by LoadGlfw.
struct GlfwApi {
// One X per entry: clang-format cannot keep these lists stable.
// clang-format off
#define APERTURE_GLFW_FUNCTIONS(X)              \
    X(glfwInit)                                 \
    X(glfwTerminate)                            \
    X(glfwSetErrorCallback)                     \
    X(glfwWindowHint)                           \
    X(glfwCreateWindow)                         \
    X(glfwDestroyWindow)                        \
    X(glfwWindowShouldClose)                    \
    X(glfwSetWindowShouldClose)                 \
    X(glfwPollEvents)                           \
    X(glfwWaitEventsTimeout)                    \
    X(glfwSetWindowTitle)                       \
    X(glfwGetFramebufferSize)                   \
    X(glfwSetWindowUserPointer)                 \
    X(glfwGetWindowUserPointer)                 \
    X(glfwSetKeyCallback)                       \
    X(glfwSetCursorPosCallback)                 \
    X(glfwSetMouseButtonCallback)               \
    X(glfwSetScrollCallback)                    \
    X(glfwGetMouseButton)                       \
    X(glfwGetKey)                               \
    X(glfwVulkanSupported)                      \
    X(glfwGetRequiredInstanceExtensions)        \
    X(glfwCreateWindowSurface)                  \
    X(glfwGetPhysicalDevicePresentationSupport)
// clang-format on
#define APERTURE_GLFW_MEMBER(name) decltype(&::name) name = nullptr;
    APERTURE_GLFW_FUNCTIONS(APERTURE_GLFW_MEMBER)
#undef APERTURE_GLFW_MEMBER
};

/// Opens libglfw.so.3 once per process. Throws std::runtime_error that names the Debian
/// package when the library or one of its functions is missing.
const GlfwApi& LoadGlfw();

}  // namespace aperture::viewer
