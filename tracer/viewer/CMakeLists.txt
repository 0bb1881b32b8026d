# The interactive viewer (`aperture view`): host-side pieces first.

add_library(aperture_viewer STATIC
  accumulator.cpp
  orbit_camera.cpp
  script.cpp
  view_options.cpp)
target_include_directories(aperture_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_viewer PUBLIC aperture_cli aperture_render aperture_util)

aperture_add_test(viewer_tests
  SOURCES accumulator_test.cpp orbit_camera_test.cpp script_test.cpp view_options_test.cpp
  LIBS aperture_viewer)
