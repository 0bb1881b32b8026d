# The `aperture` binary and its subcommands: render, convert, view, experiment, list-devices.
# On top of every library (added last); nothing below includes apps/.
add_library(aperture_app STATIC
  options.cpp
  flag_checks.cpp
  render_setup.cpp
  render_command.cpp
  render_session.cpp
  stats_file.cpp
  convert_command.cpp
  view_options.cpp
  view_command.cpp
  experiment_command.cpp)
target_include_directories(aperture_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_app PUBLIC aperture_integrators aperture_viewer aperture_converters aperture_util)
# `aperture experiment` runs python3 -m aperture_tools.experiments with python/ on PYTHONPATH.
set_source_files_properties(experiment_command.cpp PROPERTIES
  COMPILE_DEFINITIONS "APERTURE_PYTHON_PATH=\"${PROJECT_SOURCE_DIR}/python\"")

add_executable(aperture main.cpp)
target_link_libraries(aperture PRIVATE aperture_app)
target_compile_definitions(aperture PRIVATE APERTURE_VERSION="${PROJECT_VERSION}")
# build/tracer/cli/aperture, where the scripts, the docs, the Python tests and the GPU pack
# (bench/pack_gpu.sh) have always found it; the experiment launcher's ../../../ fallback too.
set_target_properties(aperture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tracer/cli)

# Flag parsing and every flag combination of render and view (no device).
aperture_add_test(options_tests
  SOURCES options_test.cpp flag_checks_test.cpp view_options_test.cpp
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
