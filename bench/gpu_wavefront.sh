#!/usr/bin/env bash
# One call on the GPU machine over a packed build (.gpu) with aperture, wavefront_tests and
# aperture_wavefront_bench: the wavefront tests on the real GPU (subgroup size 32 there, 8 on
# lavapipe), the wavefront-vs-megakernel benchmark at 800x800 and a few CLI renders of the
# sample scene per variant. Results go to $OUT: wavefront_tests.txt, wavefront.json,
# wavefront_cli.txt. Pack first (here):
#   ../shared/gpu/pack.sh .gpu build-conv/tracer/cli/aperture \
#       build-conv/tracer/integrators/wavefront/wavefront_tests build-conv/bench/aperture_wavefront_bench
set -uo pipefail
out=${OUT:-out/gpu}
mkdir -p "$out"
here=$(pwd)
[[ -e /work/main ]] || { mkdir -p /work && ln -s "$here" /work/main; }
run=.gpu/run.sh
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
$run wavefront_tests --gtest_brief=1 > "$out/wavefront_tests.txt" 2>&1
grep -E "PASSED|FAILED" "$out/wavefront_tests.txt"
APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=${SPP:-4} $run aperture_wavefront_bench \
  --benchmark_out="$out/wavefront.json" --benchmark_out_format=json \
  --benchmark_repetitions=3 --benchmark_min_time=0.2 2>&1 | grep -E "median|^BM_" | tail -40
tmp=$(mktemp -d)
{
  for impl in "--kernel specialized" "--integrator-impl wavefront --compaction none" \
              "--integrator-impl wavefront --compaction atomic" \
              "--integrator-impl wavefront --compaction subgroup" \
              "--integrator-impl wavefront --compaction scan"; do
    echo "== $impl"
    $run aperture render scenes/sampleScene.txt --spp 256 --seed 1 -o "$tmp/s.exr" $impl 2>&1 | tail -2
  done
} > "$out/wavefront_cli.txt" 2>&1
cat "$out/wavefront_cli.txt"
