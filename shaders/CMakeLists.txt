# The shared path step's GLSL (lib/, shared/): what every integrator's kernels include. The
# integrators' own kernels sit beside their host code (tracer/renderers/*/).
# Embedded for the kernels that are compiled again at run time with a small scene baked in
# (tracer/kernels/baked_kernel.h); each integrator embeds its own kernels beside it.
file(GLOB glsl_libs RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS lib/*.glsl)
aperture_embed_glsl(aperture_glsl_sources shared_glsl_sources.h kSharedGlslSources
  shared/gpu_types.h shared/spec_constants.h ${glsl_libs})
add_subdirectory(tests)
