cmake_minimum_required(VERSION 3.25)
project(aperture VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(APERTURE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(APERTURE_STATIC_RUNTIME "Link libstdc++/libgcc statically so binaries travel to the GPU machine" ON)
# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (README, "Tests", has
# the command, its timeouts and the last result):
#   cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAPERTURE_SANITIZE=ON
#   ctest --test-dir build-asan -j2 --timeout 3600
option(APERTURE_SANITIZE "Build with -fsanitize=address,undefined (gcc or clang)" OFF)
# libFuzzer targets of fuzz/ (clang only); fuzz/ also configures on its own: cmake -S fuzz.
option(APERTURE_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(APERTURE_SANITIZE)
  # The sanitizer runtimes are shared libraries; a static libstdc++ beside them hides
  # allocations from ASan's interceptors.
  set(APERTURE_STATIC_RUNTIME OFF)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # cmake/lsan.supp (leaks inside the Vulkan driver) compiled into every executable made
  # below (__lsan_default_suppressions): pytest's subprocesses and gtest_discover_tests' listing
  # runs need no LSAN_OPTIONS.
  file(STRINGS ${PROJECT_SOURCE_DIR}/cmake/lsan.supp _lsan_lines REGEX "^[^#]")
  list(JOIN _lsan_lines "\\n" APERTURE_LSAN_SUPPRESSIONS)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${PROJECT_SOURCE_DIR}/cmake/lsan.supp)
  configure_file(cmake/sanitizer_defaults.cpp.in sanitizer_defaults.cpp @ONLY)
  add_library(aperture_sanitizer_defaults OBJECT
              ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_defaults.cpp)
  link_libraries(aperture_sanitizer_defaults)
endif()

add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
if(APERTURE_STATIC_RUNTIME)
  add_link_options(-static-libstdc++ -static-libgcc)
endif()

find_package(VulkanHeaders CONFIG REQUIRED)
find_package(glm REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

include(cmake/CompileShaders.cmake)
include(cmake/EmbedText.cmake)
find_package(glslang CONFIG REQUIRED)  # run-time compilation of baked kernels

if(APERTURE_BUILD_TESTS OR APERTURE_FUZZ)
  enable_testing()
endif()
if(APERTURE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The C++ sources follow .clang-format (cmake/check_format.sh names the files that do not).
  find_program(CLANG_FORMAT clang-format REQUIRED)
  add_test(NAME clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/check_format.sh)

  # The user guide (docs/, mkdocs.yml): the site builds with no warnings, and every relative
  # link in README.md and docs/ names a file and heading that exist. Without mkdocs the test
  # fails rather than skips (quickstart.sh installs it).
  find_program(APERTURE_MKDOCS mkdocs)
  find_program(APERTURE_PYTHON3 python3 REQUIRED)
  if(APERTURE_MKDOCS)
    add_test(NAME docs_site
      COMMAND ${APERTURE_MKDOCS} build --strict --config-file ${PROJECT_SOURCE_DIR}/mkdocs.yml
              --site-dir ${CMAKE_BINARY_DIR}/docs-site
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  else()
    add_test(NAME docs_site COMMAND sh -c "echo 'docs_site: mkdocs not found (apt-get install mkdocs, or ./quickstart.sh)' >&2; exit 1")
  endif()
  add_test(NAME docs_links
    COMMAND ${APERTURE_PYTHON3} ${PROJECT_SOURCE_DIR}/docs/check_links.py ${PROJECT_SOURCE_DIR})
  # The commands of the pages' ```console blocks marked <!-- run -->, against this build's binary.
  add_test(NAME docs_commands
    COMMAND ${APERTURE_PYTHON3} ${PROJECT_SOURCE_DIR}/docs/check_links.py --run ${CMAKE_BINARY_DIR}
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_site docs_links docs_commands PROPERTIES TIMEOUT 120)
endif()

# aperture_add_test(NAME SOURCES... LIBS ...): one GoogleTest executable registered with CTest.
function(aperture_add_test name)
  if(NOT APERTURE_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    APERTURE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(shaders)
add_subdirectory(tracer)
add_subdirectory(converters)
add_subdirectory(validation)
add_subdirectory(bench)
add_subdirectory(apps)  # the binary and its subcommands sit on top of every library
add_subdirectory(python)  # the Python package and its pytest tests (after the aperture target)
if(APERTURE_FUZZ)
  add_subdirectory(fuzz)
endif()
