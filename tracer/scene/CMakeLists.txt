add_library(aperture_scene STATIC
  scene.cpp
  camera.cpp
  tokenizer.cpp
  parser.cpp
  parser_blocks.cpp
  parser_camera.cpp
  edition_detect.cpp
  tolerant_numbers.cpp
  mesh_path_resolver.cpp
  json_source_map.cpp
  json_materials.cpp
  json_scene_reader.cpp
  gltf_loader.cpp
  scene_checks.cpp
  emitter_checks.cpp
  obj_loader.cpp
  bvh.cpp)
target_include_directories(aperture_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_scene PUBLIC glm::glm aperture_util)

aperture_add_test(scene_tests
  SOURCES camera_test.cpp parser_test.cpp parser_errors_test.cpp corpus_test.cpp
          scene_semantics_test.cpp scene_checks_test.cpp warning_grouping_test.cpp
          obj_loader_test.cpp bvh_test.cpp scene_test.cpp
          edition_detect_test.cpp edition_equivalence_test.cpp tolerant_rules_test.cpp
          json_scene_reader_test.cpp gltf_loader_test.cpp mesh_path_resolver_test.cpp
  LIBS aperture_scene aperture_testing)

# Why an image would be black (nothing emits, every emitter shut in an opaque object).
aperture_add_test(emitter_checks_tests
  SOURCES emitter_checks_test.cpp
  LIBS aperture_scene)
