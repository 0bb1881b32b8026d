# The megakernel on several devices, one thread each (multi_device_render.h).
add_library(aperture_multi_device STATIC
  multi_device_render.cpp
  multi_device_integrator.cpp)
target_include_directories(aperture_multi_device PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_multi_device PUBLIC aperture_megakernel Threads::Threads)

# Two logical devices on the one default physical device (lavapipe in CI), one thread each.
aperture_add_test(multi_device_tests
  SOURCES multi_device_render_test.cpp
  LIBS aperture_multi_device aperture_test_scenes aperture_validation)
