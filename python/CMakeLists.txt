# The Python side, one package: python/aperture_tools (python/README.md). Runs with Debian's
# /usr/bin/python3 and the packages quickstart.sh installs (numpy, scipy, matplotlib,
# OpenImageIO, pytest, websocket); nothing here is built. `aperture experiment ...` runs
# `python3 -m aperture_tools.experiments` with this folder on PYTHONPATH (apps/CMakeLists.txt
# compiles the path into apps/experiment_command.cpp).

if(NOT APERTURE_BUILD_TESTS)
  return()
endif()

# One CTest entry per pytest file. A test whose tool (povray, chromium, Slurm) is missing is
# skipped by pytest with its reason; -rs prints the reason and the entry shows as Skipped in
# CTest (never a silent pass). Without the package's dependencies pytest fails at import.
set(_pytest_env
  "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
  "APERTURE_BINARY=$<TARGET_FILE:aperture>"
  "APERTURE_COMPARE=$<TARGET_FILE:aperture-compare>"
  "PYTHONDONTWRITEBYTECODE=1")

function(aperture_pytest name file timeout)
  add_test(NAME ${name}
    COMMAND /usr/bin/python3 -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/${file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${_pytest_env}" TIMEOUT ${timeout}
                       SKIP_REGULAR_EXPRESSION "SKIPPED \\[" ${ARGN})
endfunction()

aperture_pytest(python_images test_images.py 120)
# Stacking of Mitsuba runs into the stored references (validation/references/README.md).
aperture_pytest(references_stack_runs references/test_stack_runs.py 120)
# A Mitsuba install whose symbolic links were flattened (the shared one, 2026-12-22) is repaired.
aperture_pytest(references_mitsuba_install references/test_mitsuba_install.py 60)
# The corpus cross-check on the upstream scenes copied into scenes/upstream/ (about 30 s).
aperture_pytest(references_corpus references/test_corpus.py 600)
foreach(t expfile metrics report flag_check not_applicable)
  aperture_pytest(experiments_${t} experiments/test_${t}.py 300)
endforeach()
# Many runs of the stand-in renderer, each paying OpenImageIO's import: 45 s of CPU (9 s with
# the former hand-written EXR writer), 181-299 s of wall time on the shared 2-core machine at
# load 12 (2026-12-16).
aperture_pytest(experiments_runner experiments/test_runner.py 900)
# The renders share the device: one GPU test at a time keeps their timings honest.
# stored_reference: an experiment against a stored Mitsuba reference, the biased variant's
# floor (about 25 s).
foreach(t end_to_end headless slurm stored_reference time_to_error)
  aperture_pytest(experiments_${t} experiments/test_${t}.py 300 RESOURCE_LOCK lavapipe_experiments)
endforeach()
aperture_pytest(povray_convert_all povray_reference/test_convert_all.py 300 LABELS povray)
aperture_pytest(povray_markers povray_reference/test_markers.py 300 LABELS povray)
aperture_pytest(povray_direct_mode povray_reference/test_direct_mode.py 300 LABELS povray)
aperture_pytest(povray_direct_validation_scenes povray_reference/test_direct_mode_validation_scenes.py 300 LABELS povray)
aperture_pytest(povray_gi_mode povray_reference/test_gi_mode.py 600 LABELS povray)
aperture_pytest(bench_report bench_report/ 300)
# `aperture convert --to mitsuba` on every shipped scene; rendering the XML in Mitsuba 3 skips
# with the reason when none starts (APERTURE_MITSUBA points at a working mitsuba.sh).
aperture_pytest(mitsuba_xml test_mitsuba_xml.py 300)
# kill -9 of `aperture experiment run` at random moments, resumed to the same results (~45 s).
aperture_pytest(experiment_kill9_resume reliability/test_experiment_kill9.py 600
                RESOURCE_LOCK lavapipe_experiments)
# Mutated experiment files through `aperture experiment list`, 30 s (APERTURE_FUZZ_SECONDS);
# seeds: validation/experiments/examples/ and fuzz/regressions/experiment_file/.
aperture_pytest(experiment_file_fuzz reliability/test_experiment_file_fuzz.py 300 LABELS fuzz)
