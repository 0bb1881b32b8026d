# POV-Ray reference tests (Python 3 with numpy, povray on PATH). Included from
# converters/CMakeLists.txt; each gets the aperture binary and the EXR->PFM helper.
if(NOT APERTURE_BUILD_TESTS)
  return()
endif()
find_program(POVRAY_EXECUTABLE povray)
set(APERTURE_PYTHON /usr/bin/python3)

function(aperture_povray_test name script timeout)
  add_test(NAME ${name}
    COMMAND ${APERTURE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
            $<TARGET_FILE:aperture> $<TARGET_FILE:aperture-exr2pfm>)
  set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS povray)
  if(NOT POVRAY_EXECUTABLE)
    set_tests_properties(${name} PROPERTIES DISABLED TRUE)
  endif()
endfunction()

aperture_povray_test(povray_convert_all test_convert_all.py 300)
aperture_povray_test(povray_markers test_markers.py 300)
aperture_povray_test(povray_direct_mode test_direct_mode.py 300)
aperture_povray_test(povray_gi_mode test_gi_mode.py 600)
