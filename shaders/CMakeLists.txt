aperture_compile_shaders(aperture_shaders
  path_trace.comp
  path_trace.comp:MESHES)
add_subdirectory(tests)
