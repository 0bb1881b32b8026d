# Stored references of independent renderers (validation/references/README.md): the CTest that
# compares Aperture against the stored EXRs. They are written by the Python package
# (python -m aperture_tools.references.regenerate).

# Aperture against every stored reference of manifest.txt (renders with the aperture binary;
# about a minute on 2 cores).
aperture_add_test(stored_references_tests
  SOURCES stored_references_test.cpp
  LIBS aperture_validation)
if(TARGET stored_references_tests)
  target_compile_definitions(stored_references_tests PRIVATE
    APERTURE_BINARY="$<TARGET_FILE:aperture>")
  add_dependencies(stored_references_tests aperture)
  # The test cases are the manifest's lines, read at run time, and CTest lists them by running
  # the binary after it is linked: an edited manifest rebuilds it, so a new reference is a test.
  set_property(SOURCE stored_references_test.cpp APPEND PROPERTY OBJECT_DEPENDS
               ${CMAKE_CURRENT_SOURCE_DIR}/manifest.txt)
endif()

# The GPU references (gpu/, made by validation/gpu_references.sh on an NVIDIA GPU): the tool
# that stacks their super-sampled replicas and compares fresh renders with them, and the CTest
# that checks each against the Mitsuba reference of its scene (two files per scene, no
# rendering, seconds).
add_executable(aperture-gpu-reference gpu_reference_tool.cpp)
target_link_libraries(aperture-gpu-reference PRIVATE aperture_validation)
aperture_add_test(gpu_references_tests
  SOURCES gpu_references_test.cpp
  LIBS aperture_validation)
if(TARGET gpu_references_tests)
  # The cases are gpu/manifest.txt's lines, read when CTest lists them: an edit relinks.
  set_property(SOURCE gpu_references_test.cpp APPEND PROPERTY OBJECT_DEPENDS
               ${CMAKE_CURRENT_SOURCE_DIR}/gpu/manifest.txt)
endif()
