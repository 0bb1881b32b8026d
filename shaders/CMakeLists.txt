aperture_compile_shaders(aperture_shaders
  path_trace.comp
  path_trace.comp:MESHES)
# The shared path step's GLSL (lib/, shared/), embedded for the kernels that are compiled again
# at run time with a small scene baked in (tracer/render/baked_kernel.h); each integrator
# embeds its own kernels beside it.
file(GLOB glsl_libs RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS lib/*.glsl)
aperture_embed_glsl(aperture_glsl_sources shared_glsl_sources.h kSharedGlslSources
  shared/gpu_types.h shared/spec_constants.h ${glsl_libs})
aperture_embed_glsl(aperture_megakernel_glsl_sources megakernel_glsl_sources.h
  kMegakernelGlslSources path_trace.comp)
file(GLOB wavefront_glsl RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS wavefront/*.glsl)
aperture_embed_glsl(aperture_wavefront_glsl_sources wavefront_glsl_sources.h
  kWavefrontGlslSources wavefront/wf_extend.comp wavefront/wf_shade.comp wavefront/wf_types.h
  ${wavefront_glsl})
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
