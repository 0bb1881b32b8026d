# What tests and benchmarks build their cases from, never linked into the binary: scenes in the
# format's text (test_scenes), generated meshes (mesh_generator) and the GPU tests' helpers.
add_library(aperture_testing STATIC test_scenes.cpp nan_scene.cpp mesh_generator.cpp)
target_include_directories(aperture_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_testing PUBLIC aperture_model aperture_scene)
