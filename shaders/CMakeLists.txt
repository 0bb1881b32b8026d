aperture_compile_shaders(aperture_shaders
  path_trace.comp)
add_subdirectory(tests)
