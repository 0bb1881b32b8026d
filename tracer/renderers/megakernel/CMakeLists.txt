# The megakernel: one thread runs whole paths (megakernel_renderer.h, path_trace.comp).
aperture_compile_shaders(aperture_megakernel_shaders
  path_trace.comp
  path_trace.comp:MESHES)
# Its source again, for the kernel compiled at run time with the scene baked in.
aperture_embed_glsl(aperture_megakernel_glsl_sources megakernel_glsl_sources.h
  kMegakernelGlslSources path_trace.comp)

add_library(aperture_megakernel STATIC
  megakernel_renderer.cpp adaptive_sampling.cpp)
target_include_directories(aperture_megakernel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_megakernel PUBLIC aperture_kernels)
target_link_libraries(aperture_megakernel PRIVATE aperture_megakernel_shaders
  aperture_megakernel_glsl_sources)

# The megakernel, and the core's choices it runs (baked scenes, kernel features, geometry
# placement, path regeneration); ThinLens checks the wavefront beside it.
aperture_add_test(megakernel_tests
  SOURCES megakernel_renderer_test.cpp medium_test.cpp motion_blur_test.cpp path_regeneration_test.cpp
    baked_kernel_render_test.cpp kernel_features_render_test.cpp
    geometry_placement_render_test.cpp
  LIBS aperture_megakernel aperture_wavefront aperture_testing aperture_validation
    aperture_megakernel_glsl_sources)

aperture_add_test(mesh_render_tests
  SOURCES mesh_render_test.cpp
  LIBS aperture_megakernel aperture_testing)

# --adaptive: the allocation on made-up pilots, and the renders on the device.
aperture_add_test(adaptive_sampling_tests
  SOURCES adaptive_sampling_test.cpp adaptive_render_test.cpp
  LIBS aperture_megakernel aperture_testing)
