# The interactive viewer (`aperture view`). GLFW is opened at run time (glfw_library.h), so
# only its headers are needed to build and the render path links no window system.
find_path(GLFW_INCLUDE_DIR GLFW/glfw3.h REQUIRED)

add_library(aperture_viewer STATIC
  accumulator.cpp
  glfw_library.cpp
  input.cpp
  orbit_camera.cpp
  presenter.cpp
  script.cpp
  view_options.cpp
  viewer.cpp)
target_include_directories(aperture_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(aperture_viewer SYSTEM PRIVATE ${GLFW_INCLUDE_DIR})
target_link_libraries(aperture_viewer PUBLIC aperture_cli aperture_render aperture_util ${CMAKE_DL_LIBS})

# The `view` subcommand lives in tracer/cli/main.cpp; the executable is defined there.
target_link_libraries(aperture PRIVATE aperture_viewer)

aperture_add_test(viewer_tests
  SOURCES accumulator_test.cpp orbit_camera_test.cpp script_test.cpp view_options_test.cpp
  LIBS aperture_viewer)

# The viewer for real: Xvfb, scripted and xdotool input, the saved image against
# `aperture render` of the same camera (statistically), the window's pixels against the
# viewer's own capture, and the no-display error.
if(APERTURE_BUILD_TESTS)
  add_test(NAME viewer_xvfb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_xvfb_test.sh
                   $<TARGET_FILE:aperture> $<TARGET_FILE:aperture-compare>
                   ${PROJECT_SOURCE_DIR}/scenes/sampleScene.txt)
  set_tests_properties(viewer_xvfb PROPERTIES TIMEOUT 120)
endif()
