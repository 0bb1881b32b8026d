# The integrators, one folder each with its kernels and its tests; each knows only the core
# (tracer/render/) and the shared path step (shaders/lib/, shaders/shared/). The factory here
# is the one place that knows all three.
add_subdirectory(megakernel)
add_subdirectory(wavefront)
add_subdirectory(multi_device)

add_library(aperture_renderers STATIC renderer_factory.cpp)
target_link_libraries(aperture_renderers PUBLIC aperture_megakernel aperture_wavefront
  aperture_multi_device)

# The factory and the tables, and what both integrators' pipelines share (spec constants).
aperture_add_test(renderer_tests
  SOURCES renderer_test.cpp kernel_specialization_test.cpp
  LIBS aperture_renderers aperture_testing aperture_megakernel_shaders
    aperture_wavefront_shaders)
