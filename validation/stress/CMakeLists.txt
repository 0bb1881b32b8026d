# Numerical stress tests: the scenes of scenes/stress/ must render finite, leak no light and,
# when only scaled or moved, match the unscaled sample statistically.
aperture_add_test(validation_stress_tests
  SOURCES stress_test.cpp sliver_bvh_test.cpp
  LIBS aperture_validation_gpu aperture_validation)
# Re-intersection fuzzing of the shipped ray-spawning code in the shader (T7), a few seconds.
aperture_add_test(validation_reintersect_tests
  SOURCES reintersect_fuzz_test.cpp
  LIBS aperture_validation_gpu)
