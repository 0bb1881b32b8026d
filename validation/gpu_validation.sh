#!/usr/bin/env bash
# The whole validation and stored-reference suites on the GPU machine, one summary file.
#
#   validation/gpu_validation.sh --pack [BUILD]      here: pack BUILD's test binaries into .gpu
#   bash validation/gpu_validation.sh                there (carry .gpu): run them, write
#                                                    $OUT/gpu_validation_summary.txt
#   validation/gpu_validation.sh --local [BUILD]     here: the same run on BUILD's binaries and
#                                                    the default Vulkan device (lavapipe)
#   options of a run: --filter GTEST_FILTER (one filter for every binary), --only a,b (binaries;
#   mitsuba_scene_table and gpu_reference_check name the last stages), --table-spp N
#   (Aperture's spp in mitsuba_scene_table, 1024)
#
# After the suites, mitsuba_scene_table.sh renders every stored Mitsuba reference's scene and
# prints one line per scene (per-pixel Welch pass fraction, image-mean z, PASS/FAIL) and the
# pass count: the table of docs/validation.md, on this device. Then gpu_reference_check
# (gpu_references.sh check) renders each scene of validation/references/gpu/manifest.txt at
# 1/16 of its GPU reference's spp and compares the two: a test that resolves ~0.1%.
#
# The tests find scenes and references through the source folder compiled into them, and
# stored_references_tests / validation_unit_tests run the aperture / aperture-compare binaries
# at their build paths: --pack records those paths in .gpu/PATHS, and a run there links each
# one that does not exist to this checkout or to the packed binary (run.sh's environment, which
# the test processes inherit, lets the packed binaries find their libraries and the driver).
# Exit status: 0 when every suite passed, 1 otherwise (the summary says which tests failed).
set -uo pipefail

# Binary (path under the build folder) and what it checks.
suites=(
  "validation/validation_unit_tests|statistics, metrics, the pixel test, aperture-compare"
  "validation/validation_glsl_tests|warps, lobes, Fresnel, emitters, light sampling, samplers (T1-T6)"
  "validation/validation_render_tests|analytic scenes x 6 estimators, determinism, independence, convergence"
  "validation/stress/validation_stress_tests|stress scenes: finite, no leaks, their Mitsuba references"
  "validation/stress/validation_reintersect_tests|re-intersection fuzzing (T7)"
  "validation/references/stored_references_tests|the stored Mitsuba references of manifest.txt"
  "tracer/renderers/megakernel/megakernel_tests|Medium.* (the pr13 SSS scene's Mitsuba reference)|Medium.*"
)
helpers=(aperture validation/aperture-compare validation/references/aperture-gpu-reference)

mode=gpu build=build filter="" only="" table_spp=1024
while (($#)); do
  case $1 in
    --pack) mode=pack; [[ ${2:-} && $2 != --* ]] && { build=$2; shift; } ;;
    --local) mode=local; [[ ${2:-} && $2 != --* ]] && { build=$2; shift; } ;;
    --filter) filter=$2; shift ;;
    --only) only=$2; shift ;;
    --table-spp) table_spp=$2; shift ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "gpu_validation.sh: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
here=$(pwd)
[[ $mode == local ]] && build=$(cd "$build" && pwd)

if [[ $mode == pack ]]; then
  set -e
  bins=("${helpers[@]}")
  for s in "${suites[@]}"; do bins+=("${s%%|*}"); done
  rm -rf .gpu
  ../shared/gpu/pack.sh .gpu "${bins[@]/#/$build/}" >/dev/null
  abs=$(cd "$build" && pwd)
  {
    echo "source $(cd "$(dirname "$0")/.." && pwd)"
    for b in "${helpers[@]}"; do echo "binary $abs/$b $(basename "$b")"; done
  } > .gpu/PATHS
  git rev-parse HEAD > .gpu/COMMIT 2>/dev/null || true
  for b in .gpu/bin/*; do strip "$b" 2>/dev/null || true; gzip -9 "$b"; done
  du -sh .gpu
  exit 0
fi

out=${OUT:-out/gpu_validation}
mkdir -p "$out"
summary=$out/gpu_validation_summary.txt
logs=$(mktemp -d)
if [[ $mode == gpu ]]; then
  [[ -x .gpu/run.sh ]] || { echo "no .gpu/run.sh: pack first (--pack BUILD) and carry .gpu" >&2; exit 2; }
  for f in .gpu/bin/*.gz; do [[ -e $f ]] && gunzip -f "$f"; done
  chmod +x .gpu/bin/*
  # The paths compiled into the tests: the source folder and the helper binaries.
  while read -r kind path name; do
    [[ -e $path ]] && continue
    mkdir -p "$(dirname "$path")" 2>/dev/null
    if [[ $kind == source ]]; then ln -s "$here" "$path"; else ln -s "$here/.gpu/bin/$name" "$path"; fi \
      || echo "warning: cannot link $path (tests that need it will fail)" >&2
  done < .gpu/PATHS
  device=$(nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null | head -1)
  commit=$(cat .gpu/COMMIT 2>/dev/null)
else
  device="default Vulkan device ($(vulkaninfo --summary 2>/dev/null | grep -m1 deviceName | sed 's/.*= //'))"
  commit=$(git rev-parse HEAD 2>/dev/null)
fi
export APERTURE_CACHE_DIR=${APERTURE_CACHE_DIR:-$(mktemp -d)}

{
  echo "# Aperture validation on ${device:-unknown device}"
  echo "# commit ${commit:-unknown}, started $(date -u '+%Y-%m-%d %H:%M:%S UTC'), mode $mode${filter:+, filter $filter}"
  echo "# suite | result | tests passed/run | seconds | what it checks"
} > "$summary"
failed_any=0 failures=""
for s in "${suites[@]}"; do
  IFS='|' read -r path what suite_filter <<< "$s"
  name=$(basename "$path")
  [[ -n $only && ",$only," != *",$name,"* ]] && continue
  if [[ $mode == gpu ]]; then exe=$here/.gpu/bin/$name; cmd=("$here/.gpu/run.sh" "$name"); else
    exe=$build/$path; cmd=("$exe"); fi
  if [[ ! -x $exe ]]; then
    echo "$name | MISSING | 0/0 | 0 | $what" >> "$summary"; failed_any=1; continue
  fi
  f=${filter:-${suite_filter:-*}}
  start=$(date +%s)
  # The tests write their failure images under the working folder: one per suite.
  mkdir -p "$logs/$name"
  (cd "$logs/$name" && "${cmd[@]}" --gtest_filter="$f" --gtest_color=no) > "$logs/$name.log" 2>&1
  rc=$?
  seconds=$(( $(date +%s) - start ))
  # Per-test result lines end in their time: "[       OK ] Suite.Test (12 ms)".
  ok=$(grep -cE '^\[       OK \] .* \([0-9]+ ms\)$' "$logs/$name.log")
  bad=$(grep -cE '^\[  FAILED  \] .* \([0-9]+ ms\)$' "$logs/$name.log")
  skipped=$(grep -cE '^\[  SKIPPED \] .* \([0-9]+ ms\)$' "$logs/$name.log")
  ran=$((ok + bad + skipped))
  if [[ $rc -eq 0 && $bad -eq 0 && $ran -gt 0 ]]; then
    result=PASS
  elif [[ $rc -eq 0 && $ran -eq 0 ]]; then
    # With a filter of ours a suite may hold no matching test; without one that is a failure.
    result="NO TESTS"; [[ -n $filter ]] || failed_any=1
  else
    result=FAIL; failed_any=1
  fi
  note=""; ((skipped > 0)) && note=" ($skipped skipped)"
  echo "$name | $result | $ok/$ran$note | $seconds | $what" >> "$summary"
  # Each failed test with the first lines of what it printed.
  while read -r test; do
    failures+="## $name: $test"$'\n'
    failures+=$(awk -v t="[ RUN      ] $test" 'index($0, t) == 1 {on = 1; next}
        on && (index($0, "[  FAILED  ]") == 1 || index($0, "[       OK ]") == 1) {exit} on' \
      "$logs/$name.log" | grep -vE '^[[:space:]]*$' | head -12)$'\n'
  done < <(grep -E '^\[  FAILED  \] .* \([0-9]+ ms\)$' "$logs/$name.log" | sed -E 's/^\[  FAILED  \] ([^ ,]+).*/\1/')
  if [[ $rc -ne 0 && $ran -eq 0 ]]; then
    failures+="## $name: exit $rc before any test"$'\n'"$(tail -12 "$logs/$name.log")"$'\n'
  fi
done
# Each stored Mitsuba reference's scene against it: one line per scene and the pass count.
table=""
if [[ -z $only || ",$only," == *",mitsuba_scene_table,"* ]]; then
  what="per-pixel Welch against each stored Mitsuba 3 reference, $table_spp spp (table below)"
  if [[ $mode == gpu ]]; then
    apexe=$here/.gpu/bin/aperture cmpexe=$here/.gpu/bin/aperture-compare
    ap="$here/.gpu/run.sh aperture" cmp="$here/.gpu/run.sh aperture-compare"
  else
    apexe=$build/aperture cmpexe=$build/validation/aperture-compare
    ap=$apexe cmp=$cmpexe
  fi
  if [[ ! -x $apexe || ! -x $cmpexe ]]; then
    echo "mitsuba_scene_table | MISSING | 0/0 | 0 | $what" >> "$summary"; failed_any=1
  else
    start=$(date +%s)
    bash "$(dirname "$0")/mitsuba_scene_table.sh" --spp "$table_spp" --aperture "$ap" \
      --compare "$cmp" --out "$out/mitsuba_scene_table" > "$logs/table.txt" 2>&1
    rc=$?
    seconds=$(( $(date +%s) - start ))
    count=$(sed -nE 's/^# ([0-9]+) of ([0-9]+) scenes pass.*/\1\/\2/p' "$logs/table.txt")
    result=PASS; [[ $rc -eq 0 && -n $count ]] || { result=FAIL; failed_any=1; }
    echo "mitsuba_scene_table | $result | ${count:-0/0} | $seconds | $what" >> "$summary"
    table=$(cat "$logs/table.txt")
  fi
fi
# Each GPU reference (validation/references/gpu/) against a fresh render on this device.
check=""
if [[ -z $only || ",$only," == *",gpu_reference_check,"* ]]; then
  what="a fresh render at 1/16 of each GPU reference's spp against it (table below)"
  if [[ $mode == gpu ]]; then apexe=$here/.gpu/bin/aperture toolexe=$here/.gpu/bin/aperture-gpu-reference
  else apexe=$build/aperture toolexe=$build/validation/references/aperture-gpu-reference; fi
  if [[ ! -s $(dirname "$0")/references/gpu/manifest.txt || ! -x $apexe || ! -x $toolexe ]]; then
    echo "gpu_reference_check | MISSING | 0/0 | 0 | $what" >> "$summary"; failed_any=1
  else
    start=$(date +%s)
    local_args=(); [[ $mode == local ]] && local_args=(--local "$build")
    OUT=$out bash "$(dirname "$0")/gpu_references.sh" check "${local_args[@]}" > "$logs/check.txt" 2>&1
    rc=$?
    seconds=$(( $(date +%s) - start ))
    count=$(sed -nE 's/^# ([0-9]+) of ([0-9]+) scenes pass.*/\1\/\2/p' "$logs/check.txt")
    result=PASS; [[ $rc -eq 0 && -n $count ]] || { result=FAIL; failed_any=1; }
    echo "gpu_reference_check | $result | ${count:-0/0} | $seconds | $what" >> "$summary"
    check=$(cat "$logs/check.txt")
  fi
fi
{
  echo "# finished $(date -u '+%Y-%m-%d %H:%M:%S UTC'): $([[ $failed_any -eq 0 ]] && echo "every suite passed" || echo "FAILURES below")"
  [[ -n $table ]] && printf '\n## mitsuba_scene_table: one line per scene\n%s\n' "$table"
  [[ -n $check ]] && printf '\n## gpu_reference_check: one line per scene\n%s\n' "$check"
  [[ -n $failures ]] && printf '\n%s' "$failures"
} >> "$summary"
cat "$summary"
rm -rf "$logs"
exit $failed_any
