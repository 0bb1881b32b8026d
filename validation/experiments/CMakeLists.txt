# The experiment runner and its reports (Python, /usr/bin/python3 with Debian's numpy,
# matplotlib, OpenImageIO and pytest; see README.md here). `aperture experiment ...` execs
# aperture_experiment.py: apps/CMakeLists.txt compiles this source path into the aperture binary.
set_property(GLOBAL PROPERTY APERTURE_EXPERIMENT_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/aperture_experiment.py")

if(APERTURE_BUILD_TESTS)
  set(_exp_env
    "APERTURE_BINARY=$<TARGET_FILE:aperture>"
    "APERTURE_COMPARE=$<TARGET_FILE:aperture-compare>"
    "PYTHONDONTWRITEBYTECODE=1")
  foreach(t expfile metrics runner report end_to_end headless slurm)
    add_test(NAME experiments_${t}
      COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${t}.py
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(experiments_${t} PROPERTIES ENVIRONMENT "${_exp_env}" TIMEOUT 300)
  endforeach()
  # The renders share the device: one GPU test at a time keeps their timings honest.
  set_tests_properties(experiments_end_to_end experiments_headless experiments_slurm
                       PROPERTIES RESOURCE_LOCK lavapipe_experiments)
endif()
