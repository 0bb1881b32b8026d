# The interactive viewer's parts: the window (GLFW, opened at run time by glfw_library.h, so only
# its headers are needed to build and the render path links no window system), the swapchain
# presenter, input, the orbit camera, scripted input, the host-side accumulation, and the loop
# that puts them together with a renderer (viewer.h). The `view` subcommand opens the window
# and answers the loop's questions from its options (apps/view_command.cpp).
find_path(GLFW_INCLUDE_DIR GLFW/glfw3.h REQUIRED)

add_library(aperture_viewer STATIC
  accumulator.cpp
  glfw_library.cpp
  input.cpp
  orbit_camera.cpp
  presenter.cpp
  script.cpp
  viewer.cpp)
target_include_directories(aperture_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(aperture_viewer SYSTEM PUBLIC ${GLFW_INCLUDE_DIR})
target_link_libraries(aperture_viewer PUBLIC aperture_render aperture_io aperture_util ${CMAKE_DL_LIBS})

aperture_add_test(viewer_tests
  SOURCES accumulator_test.cpp orbit_camera_test.cpp script_test.cpp
  LIBS aperture_viewer)
