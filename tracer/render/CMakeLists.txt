add_library(aperture_render STATIC
  path_tracer.cpp
  wavefront_tracer.cpp
  multi_device_render.cpp
  kernel_features.cpp
  kernel_specialization.cpp
  scene_buffers.cpp
  stage_timer.cpp
  geometry_placement.cpp
  baked_kernel.cpp
  batching.cpp
  film.cpp
  render_stats.cpp
  integrator.cpp
  integrator_factory.cpp
  megakernel_integrator.cpp
  wavefront_integrator.cpp
  multi_device_integrator.cpp
  sampler_choice.cpp)
target_include_directories(aperture_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_render PUBLIC aperture_vk aperture_model aperture_scene aperture_io aperture_util aperture_shaders
  aperture_wavefront_shaders)
target_link_libraries(aperture_render PRIVATE aperture_glsl aperture_glsl_sources)
target_link_libraries(aperture_render PUBLIC aperture_megakernel_glsl_sources
  aperture_wavefront_glsl_sources)

aperture_add_test(render_tests
  SOURCES film_test.cpp path_tracer_test.cpp medium_test.cpp test_scenes.cpp
    motion_blur_test.cpp
    kernel_features_test.cpp kernel_specialization_test.cpp baked_kernel_test.cpp
    geometry_placement_test.cpp
    path_regeneration_test.cpp integrator_test.cpp sampler_choice_test.cpp
  LIBS aperture_render aperture_validation)

# The mesh traversal test runs lib/bvh.glsl through its own small kernel.
aperture_compile_shaders(aperture_mesh_test_shaders mesh_trace_test.comp)
aperture_add_test(mesh_render_tests
  SOURCES mesh_upload_test.cpp mesh_trace_test.cpp mesh_render_test.cpp test_scenes.cpp
  LIBS aperture_render aperture_mesh_test_shaders)

# Two logical devices on the one default physical device (lavapipe in CI), one thread each.
aperture_add_test(multi_device_tests
  SOURCES multi_device_render_test.cpp test_scenes.cpp
  LIBS aperture_render aperture_validation)

# The wavefront integrator against the megakernel (statistical equality, determinism, spp).
aperture_add_test(wavefront_tests
  SOURCES wavefront_tracer_test.cpp wavefront_equality_test.cpp test_scenes.cpp
  LIBS aperture_render aperture_validation)
