# Scene converters (POV-Ray 3.7, Mitsuba 3, the 2014 scene format) on the tracer's own parser, OBJ loader and material
# model: the scene and model libraries only, no Vulkan.
add_library(aperture_converters STATIC
  scene_mapping.cpp
  povray.cpp
  povray_lights.cpp
  mitsuba.cpp
  cis2014_writer.cpp
  mitsuba_integrator.cpp
  mitsuba_meshes.cpp)
target_include_directories(aperture_converters PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_converters PUBLIC aperture_scene aperture_model)

aperture_add_test(converters_tests
  SOURCES povray_test.cpp mitsuba_test.cpp cis2014_writer_test.cpp mitsuba_integrator_test.cpp
    mitsuba_meshes_test.cpp
  LIBS aperture_converters)
