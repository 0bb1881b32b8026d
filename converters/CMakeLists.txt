# Scene converters (POV-Ray 3.7, Mitsuba 3) on the tracer's own parser, OBJ loader and material
# model: the scene and model libraries only, no Vulkan.
add_library(aperture_converters STATIC
  scene_mapping.cpp
  povray.cpp
  povray_lights.cpp
  mitsuba.cpp)
target_include_directories(aperture_converters PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_converters PUBLIC aperture_scene aperture_model)

aperture_add_test(converters_tests
  SOURCES povray_test.cpp mitsuba_test.cpp
  LIBS aperture_converters)

if(APERTURE_BUILD_TESTS)
  add_test(NAME mitsuba_xml COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mitsuba_xml_test.py
           $<TARGET_FILE:aperture>)
  # 77: well formed, but Mitsuba 3 was not found to render the files (reported as skipped).
  set_tests_properties(mitsuba_xml PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
