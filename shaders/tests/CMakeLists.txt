# Test kernels that run the tracer's own lib/*.glsl on arrays of inputs; only the
# validation tests link them (see validation/glsl_harness.h).
aperture_compile_shaders(aperture_test_shaders
  sampling_eval.comp
  bsdf_eval.comp
  emitter_eval.comp
  sampler_eval.comp
  reintersect_fuzz.comp)
