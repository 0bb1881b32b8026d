# The `aperture` binary and its subcommands: render, convert, view, experiment, list-devices.
# On top of every library (added last); nothing below includes apps/.
add_library(aperture_app STATIC
  option_table.cpp
  render_options.cpp
  render_setup.cpp
  render_command.cpp
  render_session.cpp
  convert_command.cpp
  view_options.cpp
  view_command.cpp
  compare_command.cpp
  version_command.cpp
  experiment_command.cpp)
target_include_directories(aperture_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_app PUBLIC aperture_renderers aperture_viewer aperture_converters aperture_validation aperture_util)
# `aperture version`'s commit, rewritten at every build when it changes (cmake/VersionInfoScript.cmake).
add_custom_target(aperture_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/apps/version_info.h
          -P ${PROJECT_SOURCE_DIR}/cmake/VersionInfoScript.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/version_info.h)
add_dependencies(aperture_app aperture_version_info)
target_include_directories(aperture_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_build_type "${CMAKE_BUILD_TYPE}")
if(_build_type STREQUAL "")
  set(_build_type "none")
endif()
set_source_files_properties(version_command.cpp PROPERTIES
  COMPILE_DEFINITIONS "APERTURE_VERSION=\"${PROJECT_VERSION}\";APERTURE_BUILD_TYPE=\"${_build_type}\"")
# `aperture experiment` runs python3 -m aperture_tools.experiments with python/ on PYTHONPATH.
set_source_files_properties(experiment_command.cpp PROPERTIES
  COMPILE_DEFINITIONS "APERTURE_PYTHON_PATH=\"${PROJECT_SOURCE_DIR}/python\"")

add_executable(aperture main.cpp)
target_link_libraries(aperture PRIVATE aperture_app)
# build/aperture; build/tracer/cli/aperture, where scripts and older docs found it, links to it.
set_target_properties(aperture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_custom_command(TARGET aperture POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/tracer/cli
  COMMAND ${CMAKE_COMMAND} -E create_symlink ../../aperture ${PROJECT_BINARY_DIR}/tracer/cli/aperture)
# `cmake --install build --prefix P` puts the binary at P/bin/aperture (its libraries are static;
# `aperture experiment` finds python/ through the source path compiled in, or APERTURE_PYTHON_PATH).
install(TARGETS aperture RUNTIME DESTINATION bin COMPONENT cli)

# `aperture compare` under the name scripts call, at build/validation/aperture-compare as before.
add_executable(aperture-compare compare_alias_main.cpp)
target_link_libraries(aperture-compare PRIVATE aperture_app)
set_target_properties(aperture-compare PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/validation)

# Flag parsing and every flag combination of render and view (no device).
aperture_add_test(options_tests
  SOURCES option_table_test.cpp options_test.cpp render_option_checks_test.cpp view_options_test.cpp
  LIBS aperture_app)

# The binary end to end: exit codes, messages, what it writes.
aperture_add_test(cli_tests
  SOURCES render_cli_test.cpp
  LIBS aperture_io)
# `render --devices` end to end on two logical devices of the default device.
aperture_add_test(multi_device_cli_tests
  SOURCES multi_device_cli_test.cpp
  LIBS aperture_io)
aperture_add_test(convert_cli_tests
  SOURCES convert_command_test.cpp
  LIBS aperture_app)
foreach(t cli_tests multi_device_cli_tests convert_cli_tests)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE APERTURE_BINARY="$<TARGET_FILE:aperture>")
    add_dependencies(${t} aperture)
  endif()
endforeach()

# The viewer for real: Xvfb, scripted and xdotool input, the saved image against
# `aperture render` of the same camera (statistically), the window's pixels against the
# viewer's own capture, and the no-display error.
if(APERTURE_BUILD_TESTS)
  add_test(NAME viewer_xvfb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_xvfb_test.sh
                   $<TARGET_FILE:aperture> $<TARGET_FILE:aperture-compare>
                   ${PROJECT_SOURCE_DIR}/scenes/sampleScene.txt)
  set_tests_properties(viewer_xvfb PROPERTIES TIMEOUT 120)
endif()

# Lost devices, out-of-memory allocations and device limits, injected (tracer/vk/device_fault.h).
aperture_add_test(device_fault_cli_tests
  SOURCES device_fault_cli_test.cpp
  LIBS aperture_io)
if(TARGET device_fault_cli_tests)
  target_compile_definitions(device_fault_cli_tests PRIVATE APERTURE_BINARY="$<TARGET_FILE:aperture>")
  add_dependencies(device_fault_cli_tests aperture)
endif()
