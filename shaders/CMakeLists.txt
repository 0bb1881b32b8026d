aperture_compile_shaders(aperture_shaders
  path_trace.comp
  path_trace.comp:MESHES)
# The sources of the kernels that trace the scene (the megakernel, the wavefront's extend and
# shade), compiled again at run time with a small scene baked in (tracer/render/baked_kernel.h).
file(GLOB glsl_libs RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS lib/*.glsl
  wavefront/*.glsl)
aperture_embed_glsl(aperture_glsl_sources path_trace.comp wavefront/wf_extend.comp
  wavefront/wf_shade.comp shared/gpu_types.h shared/spec_constants.h wavefront/wf_types.h
  ${glsl_libs})
add_subdirectory(tests)

# Wavefront integrator (tracer/render/wavefront_tracer.cpp): one kernel per stage.
aperture_compile_shaders(aperture_wavefront_shaders
  wavefront/wf_setup.comp
  wavefront/wf_generate.comp
  wavefront/wf_extend.comp
  wavefront/wf_extend.comp:MESHES
  wavefront/wf_shade.comp
  wavefront/wf_shade.comp:MESHES
  wavefront/wf_compact.comp
  wavefront/wf_compact_scan.comp
  wavefront/wf_sort.comp
  wavefront/wf_accumulate.comp)
