# The renderers' shared host core: settings and the names of their choices, film, batching and
# the batch loop, stats, scene buffers and the Renderer interface. How kernels are built from
# the settings is one floor up (tracer/kernels/); each renderer lives in its own folder under
# tracer/renderers/, above both.
add_library(aperture_render STATIC
  render_choices.cpp
  scene_buffers.cpp
  stage_timer.cpp
  batching.cpp
  batch_loop.cpp
  film.cpp
  render_stats.cpp
  stats_file.cpp)
target_include_directories(aperture_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_render PUBLIC aperture_vk aperture_model aperture_scene aperture_io aperture_util)

aperture_add_test(render_tests
  SOURCES batching_test.cpp batch_loop_test.cpp film_test.cpp
  LIBS aperture_render aperture_testing)

# The mesh upload, and the traversal of lib/bvh.glsl through its own small kernel.
aperture_compile_shaders(aperture_mesh_test_shaders mesh_trace_test.comp)
aperture_add_test(mesh_tests
  SOURCES mesh_upload_test.cpp mesh_trace_test.cpp
  LIBS aperture_kernels aperture_testing aperture_mesh_test_shaders)
