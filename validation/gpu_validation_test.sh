#!/usr/bin/env bash
# The summary logic of gpu_validation.sh, on stand-in test binaries (no device needed): a suite
# that passes, one that fails (its test and message reach the summary), one whose filter
# matches nothing, and the missing ones; exit status 1. Run by CTest from the source root.
set -uo pipefail
script=$(cd "$(dirname "$0")" && pwd)/gpu_validation.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/build/validation"
fake() {  # fake NAME BODY: a test binary that prints BODY and exits with its last line's status
  printf '#!/bin/bash\ncat <<'"'"'OUT'"'"'\n%s\nOUT\nexit %s\n' "$2" "$3" > "$tmp/build/validation/$1"
  chmod +x "$tmp/build/validation/$1"
}
fake validation_unit_tests '[ RUN      ] A.Passes
[       OK ] A.Passes (1 ms)
[  PASSED  ] 1 test.' 0
fake validation_glsl_tests '[ RUN      ] GlslLightSampling.EllipsoidConeFollowsMisDensity
light_sampling_test.cpp:294: Failure
Expected: (worstPdf) < (2e-3), actual: 0.485854 vs 0.002
[  FAILED  ] GlslLightSampling.EllipsoidConeFollowsMisDensity (2697 ms)
[ RUN      ] P/Q.R/x
[       OK ] P/Q.R/x, where GetParam() = 1 (3 ms)
[  FAILED  ] 1 test, listed below:
[  FAILED  ] GlslLightSampling.EllipsoidConeFollowsMisDensity' 1
fake validation_render_tests '[==========] 0 tests from 0 test suites ran. (0 ms total)' 0
cd "$tmp" && OUT="$tmp/out" bash "$script" --local "$tmp/build" > "$tmp/stdout" 2>&1
rc=$?
s="$tmp/out/gpu_validation_summary.txt"
fail() { echo "FAIL: $1"; cat "$s" 2>/dev/null || cat "$tmp/stdout"; exit 1; }
[[ $rc -eq 1 ]] || fail "exit status $rc, expected 1"
grep -q '^validation_unit_tests | PASS | 1/1 |' "$s" || fail "the passing suite"
grep -q '^validation_glsl_tests | FAIL | 1/2 |' "$s" || fail "the failing suite"
grep -q '^## validation_glsl_tests: GlslLightSampling.EllipsoidConeFollowsMisDensity$' "$s" || fail "the failed test's name"
grep -q 'actual: 0.485854 vs 0.002' "$s" || fail "the failed test's message"
grep -q '^validation_render_tests | NO TESTS | 0/0 |' "$s" || fail "a suite without tests"
grep -q '^stored_references_tests | MISSING |' "$s" || fail "a missing suite"
grep -q '^mitsuba_scene_table | MISSING |' "$s" || fail "the scene table without aperture binaries"
grep -q '^gpu_reference_check | MISSING |' "$s" || fail "the GPU reference check without binaries"
grep -q 'FAILURES below' "$s" || fail "the closing line"
echo "gpu_validation.sh summary logic: ok"
