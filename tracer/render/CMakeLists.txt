# The renderers' shared host core: film, batching, stats, settings, the kernels' build
# (specialization, baked scenes, geometry placement), scene buffers and the Integrator
# interface. Each renderer lives in its own folder under tracer/renderers/, above this one.
add_library(aperture_render STATIC
  kernel_features.cpp
  kernel_specialization.cpp
  scene_buffers.cpp
  stage_timer.cpp
  geometry_placement.cpp
  baked_kernel.cpp
  batching.cpp
  batch_loop.cpp
  film.cpp
  render_stats.cpp
  sampler_choice.cpp
  push_constants.cpp)
target_include_directories(aperture_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_render PUBLIC aperture_vk aperture_model aperture_scene aperture_io aperture_util)
target_link_libraries(aperture_render PRIVATE aperture_glsl aperture_glsl_sources)


aperture_add_test(render_tests
  SOURCES batching_test.cpp batch_loop_test.cpp film_test.cpp sampler_choice_test.cpp baked_kernel_test.cpp kernel_features_test.cpp
    geometry_placement_test.cpp
  LIBS aperture_render aperture_testing)

# The mesh upload, and the traversal of lib/bvh.glsl through its own small kernel.
aperture_compile_shaders(aperture_mesh_test_shaders mesh_trace_test.comp)
aperture_add_test(mesh_tests
  SOURCES mesh_upload_test.cpp mesh_trace_test.cpp
  LIBS aperture_render aperture_testing aperture_mesh_test_shaders)
