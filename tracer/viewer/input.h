// Window input gathered by GLFW's callbacks between two frames of the viewer: mouse motion
// as orbit/pan deltas in pixels, wheel steps, and key presses as the characters that
// scripts use too ('i', 'f', 'n', 'p', 'r', 's', '+', '-', 'q').
#pragma once

#include <vector>

#include "tracer/viewer/glfw_library.h"

namespace aperture::viewer {

struct Input {
    float orbitX = 0.0f, orbitY = 0.0f;  // left drag
    float panX = 0.0f, panY = 0.0f;      // right or middle drag, or shift + left drag
    float zoom = 0.0f;                   // wheel steps, positive towards the pivot
    std::vector<char> keys;
    bool haveCursor = false;
    double cursorX = 0.0, cursorY = 0.0;
};

/// The script character of a GLFW key, or 0 for keys without an action.
char KeyCharacter(int glfwKey);

/// Sets key, cursor and scroll callbacks that fill the Input the window's user pointer
/// points to.
void InstallInputCallbacks(const GlfwApi& glfw, GLFWwindow* window);

}  // namespace aperture::viewer
