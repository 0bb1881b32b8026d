# The Python side (python/README.md): the package aperture (the renderer in-process, over the
# extension module built in module/) and the pure-Python aperture_tools, run with Debian's
# /usr/bin/python3 and the packages quickstart.sh installs (numpy, scipy, matplotlib,
# OpenImageIO, pytest, websocket). `aperture experiment ...` runs
# `python3 -m aperture_tools.experiments` with this folder on PYTHONPATH (apps/CMakeLists.txt
# compiles the path into apps/experiment_command.cpp).

# The renderer in-process: the extension module aperture._aperture (python/module/), built
# where pybind11 (Debian's pybind11-dev) is installed, for one interpreter: Python_EXECUTABLE
# if given (pip's build, setup.py, passes its own), else the first python3 on the PATH that
# has numpy, else /usr/bin/python3.
# Off under APERTURE_SANITIZE: an ASan-instrumented extension loads only with the sanitizer's
# runtime preloaded into the interpreter, so its tests would fail for that alone.
if(APERTURE_SANITIZE)
  set(_aperture_module_default OFF)
else()
  set(_aperture_module_default ON)
endif()
option(APERTURE_PYTHON_MODULE "Build the Python module aperture._aperture (needs pybind11)"
       ${_aperture_module_default})
if(APERTURE_PYTHON_MODULE AND NOT DEFINED Python_EXECUTABLE)
  find_program(_aperture_path_python3 python3)
  foreach(candidate ${_aperture_path_python3} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE _numpy_missing
                    OUTPUT_QUIET ERROR_QUIET)
    if(_numpy_missing EQUAL 0)
      execute_process(COMMAND ${candidate} -c "import sys; print(sys.executable)"
                      OUTPUT_VARIABLE _resolved OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(Python_EXECUTABLE ${_resolved} CACHE FILEPATH "The interpreter the Python module is for")
      break()
    endif()
  endforeach()
endif()
if(APERTURE_PYTHON_MODULE)
  find_package(Python COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
endif()
if(APERTURE_PYTHON_MODULE AND Python_FOUND AND pybind11_FOUND)
  add_subdirectory(module)
else()
  message(STATUS "Python module: not built (APERTURE_PYTHON_MODULE=${APERTURE_PYTHON_MODULE}, "
                 "pybind11 found: ${pybind11_FOUND}, Python: ${Python_EXECUTABLE}; "
                 "apt-get install pybind11-dev python3-dev)")
endif()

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
foreach(t expfile metrics report report_checks flag_check not_applicable)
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
# The gain an exact allocation by variance could reach (--adaptive's ceiling), no renders.
aperture_pytest(experiments_adaptive_bound experiments/test_adaptive_bound.py 60)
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

# The Python module from this build: shapes, the CLI's EXR bit for bit, the CLI's errors,
# progress and Ctrl-C (python/tests/module/), in the interpreter it was built for.
if(TARGET aperture_python)
  add_test(NAME python_module
    COMMAND ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/module
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_module PROPERTIES TIMEOUT 300 RESOURCE_LOCK lavapipe_experiments
    ENVIRONMENT "${_pytest_env};APERTURE_MODULE_DIR=$<TARGET_FILE_DIR:aperture_python>"
    SKIP_REGULAR_EXPRESSION "SKIPPED \\[")
  # pip install --no-build-isolation -e into a venv (--system-site-packages), import, render.
  add_test(NAME python_pip_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/pip_install_test.sh ${Python_EXECUTABLE}
            ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scenes/sampleScene.txt)
  set_tests_properties(python_pip_install PROPERTIES TIMEOUT 600 RESOURCE_LOCK lavapipe_experiments)
  # cmake --install --component python into a fresh prefix, import from there, render.
  add_test(NAME python_cmake_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cmake_install_test.sh ${Python_EXECUTABLE}
            ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/scenes/sampleScene.txt)
  set_tests_properties(python_cmake_install PROPERTIES TIMEOUT 300 RESOURCE_LOCK lavapipe_experiments)
  # docs/examples/*.ipynb executed headless (Debian's jupyter-nbconvert and python3-ipykernel):
  # a cell that raises fails the test; the executed copy lands in the build folder.
  find_program(APERTURE_NBCONVERT jupyter-nbconvert)
  file(GLOB _notebooks ${PROJECT_SOURCE_DIR}/docs/examples/*.ipynb)
  foreach(nb IN LISTS _notebooks)
    get_filename_component(_nb_name ${nb} NAME_WE)
    if(APERTURE_NBCONVERT)
      add_test(NAME docs_notebook_${_nb_name}
        COMMAND ${APERTURE_NBCONVERT} --to notebook --execute --ExecutePreprocessor.timeout=300
                --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks ${nb}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/docs/examples)
      set_tests_properties(docs_notebook_${_nb_name} PROPERTIES TIMEOUT 300 RESOURCE_LOCK lavapipe_experiments
        ENVIRONMENT "${_pytest_env};APERTURE_MODULE_DIR=$<TARGET_FILE_DIR:aperture_python>;PYDEVD_DISABLE_FILE_VALIDATION=1")
    else()
      add_test(NAME docs_notebook_${_nb_name} COMMAND sh -c "echo 'jupyter-nbconvert not found (apt-get install jupyter-nbconvert python3-ipykernel, or ./quickstart.sh)' >&2; exit 1")
    endif()
  endforeach()
endif()
