# libFuzzer targets for every input Aperture reads (fuzz/README.md). Clang only. Two ways in:
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++   (standalone; quickstart)
#   cmake -S . -B build-clang -DAPERTURE_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++   (whole project)
# Each target compiles its own instrumented copy of the sources it fuzzes, so the fuzz build
# never needs the Vulkan side. CTest runs each target for APERTURE_FUZZ_SECONDS (default 30)
# from seed corpora gathered from the tree at configure time, then every saved regression input.
cmake_minimum_required(VERSION 3.25)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(aperture_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(glm REQUIRED)
  enable_testing()
  get_filename_component(APERTURE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
else()
  set(APERTURE_ROOT "${PROJECT_SOURCE_DIR}")
endif()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/: libFuzzer needs clang (configure with -DCMAKE_CXX_COMPILER=clang++; "
                      "Debian: clang and libclang-rt-14-dev)")
endif()

set(APERTURE_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz target runs under CTest")
set(FUZZ_SANITIZERS "address,undefined")
# -fno-sanitize-recover: a UBSan finding stops the run like a crash instead of scrolling by.
set(FUZZ_COMPILE_FLAGS -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,${FUZZ_SANITIZERS}
    -fno-sanitize-recover=all)
set(FUZZ_LINK_FLAGS -fsanitize=fuzzer,${FUZZ_SANITIZERS})

set(SCENE_SOURCES
  tracer/scene/scene.cpp tracer/scene/camera.cpp tracer/scene/tokenizer.cpp
  tracer/scene/parser.cpp tracer/scene/parser_blocks.cpp tracer/scene/parser_camera.cpp
  tracer/scene/edition_detect.cpp tracer/scene/tolerant_numbers.cpp
  tracer/scene/mesh_path_resolver.cpp tracer/scene/json_source_map.cpp
  tracer/scene/json_materials.cpp tracer/scene/json_scene_reader.cpp
  tracer/scene/gltf_loader.cpp tracer/scene/scene_checks.cpp tracer/scene/emitter_checks.cpp
  tracer/scene/obj_loader.cpp tracer/scene/bvh.cpp tracer/testing/mesh_generator.cpp
  tracer/util/did_you_mean.cpp)
set(CONVERTER_SOURCES
  converters/scene_mapping.cpp converters/povray.cpp converters/povray_lights.cpp
  converters/mitsuba.cpp converters/mitsuba_integrator.cpp converters/mitsuba_meshes.cpp
  tracer/model/material.cpp
  tracer/model/gpu_scene.cpp tracer/model/world_test.cpp
  tracer/model/mesh_upload.cpp)
list(TRANSFORM SCENE_SOURCES PREPEND "${APERTURE_ROOT}/")
list(TRANSFORM CONVERTER_SOURCES PREPEND "${APERTURE_ROOT}/")

add_library(aperture_fuzz_scene STATIC ${SCENE_SOURCES})
add_library(aperture_fuzz_converters STATIC ${CONVERTER_SOURCES})
target_link_libraries(aperture_fuzz_converters PUBLIC aperture_fuzz_scene)
foreach(lib aperture_fuzz_scene aperture_fuzz_converters)
  target_include_directories(${lib} PUBLIC "${APERTURE_ROOT}")
  target_link_libraries(${lib} PUBLIC glm::glm)
  target_compile_options(${lib} PUBLIC ${FUZZ_COMPILE_FLAGS})
  target_link_options(${lib} PUBLIC ${FUZZ_LINK_FLAGS})
endforeach()

include(${CMAKE_CURRENT_SOURCE_DIR}/seed_corpus.cmake)
set(SEED_DIR "${CMAKE_CURRENT_BINARY_DIR}/seeds")
aperture_scene_seeds("${APERTURE_ROOT}" "${SEED_DIR}/scene")
aperture_obj_seeds("${APERTURE_ROOT}" "${SEED_DIR}/obj")

add_custom_target(fuzzers)
# aperture_fuzz_target(NAME LIB DICT SEEDS): the executable, its CTest run and its regressions.
function(aperture_fuzz_target name lib dict seeds)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${lib})
  target_compile_definitions(${name} PRIVATE APERTURE_FUZZ_SCENE_DIR="${APERTURE_ROOT}/scenes")
  add_dependencies(fuzzers ${name})
  set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}")
  file(MAKE_DIRECTORY "${work}")
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: the parser must not balloon.
  add_test(NAME fuzz_${name}
           COMMAND ${name} -max_total_time=${APERTURE_FUZZ_SECONDS} -timeout=10
                   -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/${dict} "${work}" "${seeds}")
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz
                       TIMEOUT 600)
  # Every crash the fuzzers found stays fixed: each saved input runs once.
  file(GLOB regressions "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*")
  if(regressions)
    add_test(NAME fuzz_${name}_regressions COMMAND ${name} -runs=1 ${regressions})
    set_tests_properties(fuzz_${name}_regressions PROPERTIES LABELS fuzz TIMEOUT 120)
  endif()
endfunction()

aperture_fuzz_target(scene_parser_fuzzer aperture_fuzz_scene scene.dict "${SEED_DIR}/scene")
aperture_fuzz_target(obj_loader_fuzzer aperture_fuzz_scene obj.dict "${SEED_DIR}/obj")
aperture_fuzz_target(scene_converter_fuzzer aperture_fuzz_converters scene.dict "${SEED_DIR}/scene")
