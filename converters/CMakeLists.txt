# Scene converters (POV-Ray 3.7, Mitsuba 3) on the tracer's own parser and material folding.
add_library(aperture_converters STATIC
  scene_mapping.cpp
  povray.cpp
  povray_lights.cpp
  mitsuba.cpp
  obj_reader.cpp)
target_include_directories(aperture_converters PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_converters PUBLIC aperture_scene aperture_render)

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

if(APERTURE_BUILD_TESTS)
  add_test(NAME mitsuba_xml COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mitsuba_xml_test.py
           $<TARGET_FILE:aperture>)
  set_tests_properties(mitsuba_xml PROPERTIES TIMEOUT 120)
endif()
