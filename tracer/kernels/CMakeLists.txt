# Kernel building: which features a scene needs (kernel_features), the specialization constants
# and the baked scenes compiled in at run time (kernel_specialization, baked_kernel), where
# geometry is read (geometry_placement), the sampler's packing and the push constants. The
# renderers build their pipelines through it.
add_library(aperture_kernels STATIC
  kernel_features.cpp
  kernel_specialization.cpp
  geometry_placement.cpp
  baked_kernel.cpp
  sampler_choice.cpp
  push_constants.cpp)
target_include_directories(aperture_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_kernels PUBLIC aperture_render)
target_link_libraries(aperture_kernels PRIVATE aperture_glsl aperture_glsl_sources)

aperture_add_test(kernels_tests
  SOURCES sampler_choice_test.cpp baked_kernel_test.cpp kernel_features_test.cpp
    geometry_placement_test.cpp
  LIBS aperture_kernels aperture_testing)
