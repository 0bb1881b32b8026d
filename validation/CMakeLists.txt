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

add_executable(aperture-compare compare_main.cpp)
target_link_libraries(aperture-compare PRIVATE aperture_validation)

aperture_add_test(validation_unit_tests
  SOURCES statistics_test.cpp image_metrics_test.cpp image_compare_test.cpp chi2_test.cpp
  LIBS aperture_validation)
if(TARGET validation_unit_tests)
  target_compile_definitions(validation_unit_tests PRIVATE
    APERTURE_COMPARE_BINARY="$<TARGET_FILE:aperture-compare>")
  add_dependencies(validation_unit_tests aperture-compare)
endif()
