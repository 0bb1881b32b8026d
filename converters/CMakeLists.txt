# Scene converters (POV-Ray 3.7, Mitsuba 3) on the tracer's own parser and material folding.
add_library(aperture_converters STATIC
  scene_mapping.cpp
  povray.cpp
  povray_lights.cpp
  mitsuba.cpp
  obj_reader.cpp)
target_include_directories(aperture_converters PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_converters PUBLIC aperture_scene aperture_render)

# EXR -> PFM for the Python reference runner in validation/povray (numpy reads PFM).
add_executable(aperture-exr2pfm exr_to_pfm.cpp)
target_link_libraries(aperture-exr2pfm PRIVATE aperture_io)

aperture_add_test(converters_tests
  SOURCES povray_test.cpp mitsuba_test.cpp obj_reader_test.cpp
  LIBS aperture_converters)

# `aperture convert`'s own tests sit beside it in tracer/cli; registered here with the converters.
aperture_add_test(convert_cli_tests
  SOURCES ${PROJECT_SOURCE_DIR}/tracer/cli/convert_command_test.cpp
  LIBS aperture_cli)
if(TARGET convert_cli_tests)
  target_compile_definitions(convert_cli_tests PRIVATE APERTURE_BINARY="$<TARGET_FILE:aperture>")
  add_dependencies(convert_cli_tests aperture)
endif()

# The POV-Ray reference tests live in validation/povray (validation/CMakeLists.txt belongs to
# the validation tools; this keeps them out of each other's way).
add_subdirectory(${PROJECT_SOURCE_DIR}/validation/povray ${PROJECT_BINARY_DIR}/validation-povray)

if(APERTURE_BUILD_TESTS)
  add_test(NAME mitsuba_xml COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mitsuba_xml_test.py
           $<TARGET_FILE:aperture>)
  # 77: well formed, but Mitsuba 3 was not found to render the files (reported as skipped).
  set_tests_properties(mitsuba_xml PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
