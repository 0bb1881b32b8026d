# Any renderer on several devices, one thread each (device_scheduler.h).
add_library(aperture_multi_device STATIC
  device_scheduler.cpp)
target_include_directories(aperture_multi_device PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_multi_device PUBLIC aperture_render Threads::Threads)

# Two logical devices on the one default physical device (lavapipe in CI), one thread each.
aperture_add_test(multi_device_tests
  SOURCES device_scheduler_test.cpp
  LIBS aperture_multi_device aperture_megakernel aperture_wavefront aperture_testing
    aperture_validation)
