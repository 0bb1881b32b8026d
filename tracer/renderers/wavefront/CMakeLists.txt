# The wavefront renderer: one kernel per stage over queues of paths (wavefront_renderer.h).
aperture_compile_shaders(aperture_wavefront_shaders
  wf_setup.comp
  wf_generate.comp
  wf_extend.comp
  wf_extend.comp:MESHES
  wf_shade.comp
  wf_shade.comp:MESHES
  wf_compact.comp
  wf_compact_scan.comp
  wf_sort.comp
  wf_accumulate.comp
  wf_bandwidth.comp)
# The stages that trace the scene, again, for their kernels compiled at run time with the
# scene baked in, with the files they include from here.
file(GLOB wavefront_glsl RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS *.glsl)
aperture_embed_glsl(aperture_wavefront_glsl_sources wavefront_glsl_sources.h
  kWavefrontGlslSources wf_extend.comp wf_shade.comp wf_types.h ${wavefront_glsl})

add_library(aperture_wavefront STATIC
  wavefront_renderer.cpp
  wavefront_names.cpp
  wavefront_traffic.cpp
  bandwidth.cpp)
target_include_directories(aperture_wavefront PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_wavefront PUBLIC aperture_kernels)
target_link_libraries(aperture_wavefront PRIVATE aperture_wavefront_shaders
  aperture_wavefront_glsl_sources)

# Against the megakernel (statistical equality, determinism, spp).
aperture_add_test(wavefront_tests
  SOURCES wavefront_renderer_test.cpp wavefront_equality_test.cpp wavefront_traffic_test.cpp
  LIBS aperture_wavefront aperture_megakernel aperture_testing aperture_validation)
