# Validation: image metrics, statistical image comparison, chi-square tests of the shipped
# GLSL samplers, and analytic-scene renders (see validation/README.md).
option(APERTURE_FULL_VALIDATION "Register the heavier validation variants (more samples)" OFF)

add_library(aperture_validation STATIC
  statistics.cpp
  image_metrics.cpp
  image_compare.cpp
  chi2.cpp)
target_include_directories(aperture_validation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_validation PUBLIC aperture_io glm::glm)

# The GPU side: test kernels and render helpers (need a Vulkan device at run time).
add_library(aperture_validation_gpu STATIC
  glsl_harness.cpp
  render_harness.cpp
  analytic_scene.cpp)
target_include_directories(aperture_validation_gpu PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_validation_gpu PUBLIC aperture_validation aperture_megakernel
  aperture_test_shaders)

# aperture-compare, the scripts' name for `aperture compare`, is built by apps/ (its command).

aperture_add_test(validation_unit_tests
  SOURCES statistics_test.cpp image_metrics_test.cpp image_compare_test.cpp chi2_test.cpp
  LIBS aperture_validation)
aperture_add_test(validation_glsl_tests
  SOURCES sampling_test.cpp bsdf_test.cpp emitter_test.cpp emitter_test_util.cpp light_sampling_test.cpp box_face_sampling_test.cpp sampler_test.cpp
  LIBS aperture_validation_gpu aperture_testing)
aperture_add_test(validation_render_tests
  SOURCES analytic_scenes_test.cpp determinism_test.cpp convergence_test.cpp
  LIBS aperture_validation_gpu)

foreach(t validation_unit_tests validation_glsl_tests validation_render_tests)
  if(TARGET ${t} AND APERTURE_FULL_VALIDATION)
    target_compile_definitions(${t} PRIVATE APERTURE_FULL_VALIDATION=1)
  endif()
endforeach()
if(TARGET validation_unit_tests)
  target_compile_definitions(validation_unit_tests PRIVATE
    APERTURE_COMPARE_BINARY="$<TARGET_FILE:aperture-compare>")
  add_dependencies(validation_unit_tests aperture-compare)
endif()
add_subdirectory(stress)  # numerical stress scenes (scenes/stress/)
add_subdirectory(references)  # stored Mitsuba 3 references and their CTest
# The summary logic of the GPU validation script (validation/gpu_validation.sh) on stand-in
# test binaries: no device, under a second.
if(APERTURE_BUILD_TESTS)
  add_test(NAME gpu_validation_script
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gpu_validation_test.sh)
endif()
