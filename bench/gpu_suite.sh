#!/usr/bin/env bash
# One call on the GPU machine over a packed build (.gpu): the numeric test suites on the real
# GPU (its compiler fuses differently from lavapipe's), the megakernel benchmark sweeps, the
# mesh scale benchmark and the sample scene's throughput. Results go to $OUT:
#   tests.txt, megakernel.json (Google Benchmark), mesh.jsonl, sample.jsonl
# Tests find scenes through the source path compiled in (/work/main); link it if needed.
set -uo pipefail
out=${OUT:-out/gpu}
mkdir -p "$out"
here=$(pwd)
[[ -e /work/main ]] || { mkdir -p /work && ln -s "$here" /work/main; }
run=.gpu/run.sh
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
{
  for t in render_tests kernels_tests mesh_tests megakernel_tests mesh_render_tests renderer_tests \
           validation_stress_tests validation_render_tests validation_glsl_tests; do
    echo "== $t"
    $run $t --gtest_brief=1 2>&1 | tail -25
  done
} > "$out/tests.txt" 2>&1
grep -E "^== |PASSED|FAILED" "$out/tests.txt"
$run aperture_bench --benchmark_out="$out/megakernel.json" --benchmark_out_format=json \
  --benchmark_min_time=0.5 2>&1 | tail -25
$run aperture_mesh_bench --sizes 1000,10000,100000,1000000 --res 800 --spp 64 \
  --out "$out/mesh.jsonl" 2>&1 | tail -8
tmp=$(mktemp -d)
for i in 1 2 3 4 5; do
  $run aperture render scenes/sampleScene.txt --spp 2048 --seed $i --quiet -o "$tmp/s.exr" \
    --stats "$tmp/s$i.json"
  tr -d '\n' < "$tmp/s$i.json" | sed 's/  */ /g' >> "$out/sample.jsonl"; echo >> "$out/sample.jsonl"
done
grep -o '"samples_per_second": [0-9.e+]*' "$out/sample.jsonl"
