# Google Benchmark executables. Not part of the CTest suite: timings belong in benchmark
# results (bench/results/), never in unit tests.
find_package(benchmark REQUIRED)

add_executable(aperture_bench megakernel_bench.cpp ceiling_bench.cpp bench_scenes.cpp bench_render.cpp)
target_link_libraries(aperture_bench PRIVATE aperture_megakernel aperture_wavefront aperture_testing
  benchmark::benchmark)
target_compile_definitions(aperture_bench PRIVATE APERTURE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The hard-coded ceiling kernel (issue 20) for BM_CeilingRatio: reference material outside the
# project, compiled from ../shared/reference/ceiling/ when that is present (never copied in);
# without it the rows are skipped with a message, or APERTURE_CEILING_SPV names a SPIR-V file.
set(APERTURE_CEILING_SOURCE "${PROJECT_SOURCE_DIR}/../shared/reference/ceiling/pt.comp"
    CACHE FILEPATH "The ceiling kernel's GLSL (reference material, not part of the project)")
find_program(GLSLANG_VALIDATOR glslangValidator)
if(EXISTS "${APERTURE_CEILING_SOURCE}" AND GLSLANG_VALIDATOR)
  set(ceiling_spv "${CMAKE_CURRENT_BINARY_DIR}/ceiling_pt.spv")
  add_custom_command(OUTPUT "${ceiling_spv}"
                     COMMAND "${GLSLANG_VALIDATOR}" -V "${APERTURE_CEILING_SOURCE}" -o "${ceiling_spv}"
                     DEPENDS "${APERTURE_CEILING_SOURCE}" VERBATIM)
  add_custom_target(aperture_ceiling_spv DEPENDS "${ceiling_spv}")
  add_dependencies(aperture_bench aperture_ceiling_spv)
  target_compile_definitions(aperture_bench PRIVATE APERTURE_CEILING_SPV="${ceiling_spv}")
else()
  message(STATUS "ceiling kernel not found (${APERTURE_CEILING_SOURCE}) or no glslangValidator: "
                 "BM_CeilingRatio will be skipped unless APERTURE_CEILING_SPV is set")
endif()

# A smoke test that the benchmark runs at all (one tiny case, no timing asserted).
if(APERTURE_BUILD_TESTS)
  add_test(NAME bench_smoke
           COMMAND aperture_bench --benchmark_filter=BM_Megakernel/defaults/sample_closed/manual_time
                   --benchmark_min_time=0.01)
  set_tests_properties(bench_smoke PROPERTIES ENVIRONMENT "APERTURE_BENCH_RES=32")
endif()

# Mesh scale: load, BVH build, GPU memory and rays/s for 1k..1M triangles (a plain timing
# executable; bench/mesh_bench.sh runs it and keeps the results).
add_executable(aperture_mesh_bench mesh_bench.cpp)
target_link_libraries(aperture_mesh_bench PRIVATE aperture_megakernel aperture_testing)
target_compile_definitions(aperture_mesh_bench PRIVATE APERTURE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(APERTURE_BUILD_TESTS)
  add_test(NAME mesh_bench_smoke COMMAND aperture_mesh_bench --sizes 1000 --res 16 --spp 1)
endif()

# Wavefront integrator per compaction variant, with the megakernel alongside for the ratio.
add_executable(aperture_wavefront_bench wavefront_bench.cpp bench_scenes.cpp bench_render.cpp)
target_link_libraries(aperture_wavefront_bench PRIVATE aperture_wavefront aperture_megakernel aperture_testing
  benchmark::benchmark)
target_compile_definitions(aperture_wavefront_bench PRIVATE APERTURE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(APERTURE_BUILD_TESTS)
  add_test(NAME wavefront_bench_smoke
           COMMAND aperture_wavefront_bench --benchmark_filter=BM_Wavefront/scan/sample_closed/depth:1/manual_time
                   --benchmark_min_time=0.01)
  set_tests_properties(wavefront_bench_smoke PROPERTIES ENVIRONMENT "APERTURE_BENCH_RES=32")
endif()

# Benchmark rows against real renders: each row's samples per second within 10% of what
# `aperture render --stats` reports for the flags in its label (medians of interleaved rounds).
# Alone, since it compares timings (the comparison is a ratio measured in one run, not a target).
if(APERTURE_BUILD_TESTS)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME bench_agreement
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_agreement.py
                   --bench $<TARGET_FILE:aperture_wavefront_bench> --aperture $<TARGET_FILE:aperture>
                   --filter "BM_(MegakernelRef|Wavefront)/defaults/sample_closed/manual_time|BM_Wavefront/scan/sample_closed/depth:8/manual_time"
                   --rounds 3)
  set_tests_properties(bench_agreement PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
endif()
