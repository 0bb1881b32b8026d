add_library(aperture_cli STATIC
  convert_command.cpp
  options.cpp
  render_command.cpp
  stats_file.cpp)
target_include_directories(aperture_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aperture_cli PUBLIC aperture_render aperture_util aperture_converters)

add_executable(aperture main.cpp)
target_link_libraries(aperture PRIVATE aperture_cli)
target_compile_definitions(aperture PRIVATE APERTURE_VERSION="${PROJECT_VERSION}")

aperture_add_test(cli_tests
  SOURCES options_test.cpp render_cli_test.cpp
  LIBS aperture_cli)
if(TARGET cli_tests)
  target_compile_definitions(cli_tests PRIVATE APERTURE_BINARY="$<TARGET_FILE:aperture>")
  add_dependencies(cli_tests aperture)
endif()

# `render --devices` end to end on two logical devices of the default device.
aperture_add_test(multi_device_cli_tests
  SOURCES multi_device_cli_test.cpp
  LIBS aperture_io)
if(TARGET multi_device_cli_tests)
  target_compile_definitions(multi_device_cli_tests PRIVATE APERTURE_BINARY="$<TARGET_FILE:aperture>")
  add_dependencies(multi_device_cli_tests aperture)
endif()

# Lost devices, out-of-memory allocations and device limits, injected (tracer/vk/device_fault.h).
aperture_add_test(device_fault_cli_tests
  SOURCES device_fault_cli_test.cpp
  LIBS aperture_io)
if(TARGET device_fault_cli_tests)
  target_compile_definitions(device_fault_cli_tests PRIVATE APERTURE_BINARY="$<TARGET_FILE:aperture>")
  add_dependencies(device_fault_cli_tests aperture)
endif()
