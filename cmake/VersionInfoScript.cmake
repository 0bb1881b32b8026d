# Writes OUT (a header for `aperture version`) with the commit of SOURCE_DIR, rewriting it only
# when its text changes, so a build after a new commit says so and an unchanged tree rebuilds
# nothing. Run at every build by the aperture_version_info target (apps/CMakeLists.txt).
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE status ERROR_QUIET)
if(NOT status EQUAL 0 OR commit STREQUAL "")
  set(commit "unknown (not a git checkout)")
endif()
set(text "#pragma once\n#define APERTURE_COMMIT \"${commit}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
