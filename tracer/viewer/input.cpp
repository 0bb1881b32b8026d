#include "tracer/viewer/input.h"

namespace aperture::viewer {

namespace {

Input& InputOf(GLFWwindow* window) {
    return *static_cast<Input*>(LoadGlfw().glfwGetWindowUserPointer(window));
}

void OnKey(GLFWwindow* window, int key, int, int action, int) {
    const char c = KeyCharacter(key);
    // Holding +/- keeps changing the exposure; holding S must not save a file per repeat.
    const bool repeats = c == '+' || c == '-';
    if (c && (action == GLFW_PRESS || (action == GLFW_REPEAT && repeats)))
        InputOf(window).keys.push_back(c);
}

void OnCursor(GLFWwindow* window, double x, double y) {
    Input& in = InputOf(window);
    const GlfwApi& glfw = LoadGlfw();
    if (in.haveCursor) {
        const float dx = float(x - in.cursorX), dy = float(y - in.cursorY);
        const bool left = glfw.glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        const bool shift = glfw.glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                           glfw.glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
        const bool panButton =
            glfw.glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS ||
            glfw.glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
        if (panButton || (left && shift)) {
            in.panX += dx;
            in.panY += dy;
        } else if (left) {
            in.orbitX += dx;
            in.orbitY += dy;
        }
    }
    in.cursorX = x;
    in.cursorY = y;
    in.haveCursor = true;
}

void OnScroll(GLFWwindow* window, double, double dy) {
    InputOf(window).zoom += float(dy);
}

}  // namespace

char KeyCharacter(int glfwKey) {
    switch (glfwKey) {
        case GLFW_KEY_I:
            return 'i';
        case GLFW_KEY_F:
            return 'f';
        case GLFW_KEY_W:
            return 'w';
        case GLFW_KEY_N:
        case GLFW_KEY_RIGHT_BRACKET:
            return 'n';
        case GLFW_KEY_P:
        case GLFW_KEY_LEFT_BRACKET:
            return 'p';
        case GLFW_KEY_R:
            return 'r';
        case GLFW_KEY_S:
            return 's';
        case GLFW_KEY_EQUAL:
        case GLFW_KEY_KP_ADD:
            return '+';
        case GLFW_KEY_MINUS:
        case GLFW_KEY_KP_SUBTRACT:
            return '-';
        case GLFW_KEY_Q:
        case GLFW_KEY_ESCAPE:
            return 'q';
        default:
            return 0;
    }
}

void InstallInputCallbacks(const GlfwApi& glfw, GLFWwindow* window) {
    glfw.glfwSetKeyCallback(window, OnKey);
    glfw.glfwSetCursorPosCallback(window, OnCursor);
    glfw.glfwSetScrollCallback(window, OnScroll);
}

}  // namespace aperture::viewer
