# The scene as the GPU sees it, without Vulkan: the material model (what REFL, REFR and SPECEX
# mean) and the flat arrays of shapes, materials, emitters, BVHs and meshes the shaders read.
# The integrators upload these; the converters use the material model.
add_library(aperture_model STATIC
  material.cpp
  gpu_scene.cpp
  mesh_upload.cpp
  world_test.cpp)
target_include_directories(aperture_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_model PUBLIC aperture_scene glm::glm)

aperture_add_test(model_tests
  SOURCES material_test.cpp gpu_scene_test.cpp world_test_test.cpp
  LIBS aperture_model)
