#!/usr/bin/env bash
# Everything the GPU machine is for, in one call (device time is scarce), over a packed build:
#   bench/pack_gpu.sh build        # here: strips, packs and compresses the binaries into .gpu
#   bash bench/gpu_session.sh      # there, carrying .gpu
# Results in $OUT (at most 8 files come back):
#   throughput.jsonl  sample scene 800x800 depth 8, 5 x 2048 spp per kernel build, then
#                     3 interleaved rounds x 1024 spp of generic/specialized x --geometry
#   time_error.csv    variant, spp, seconds, relMSE against a 65536-spp reference (800x800)
#   tests.txt         the numeric and render test suites on the real GPU
#   megakernel.json   Google Benchmark sweeps (kernel builds x depth x closed/open, materials)
#   wavefront.json    wavefront vs megakernel benchmark; with the material sort (sort:bin) at
#                     depth 8 for subgroup and scan on the sample and scenes/materials.txt
#   mesh.jsonl        mesh scale (1k..1M triangles)
#   log.txt           everything printed
set -uo pipefail
out=${OUT:-out/gpu}
mkdir -p "$out"
exec > >(tee "$out/log.txt") 2>&1
here=$(pwd)
[[ -e /work/main ]] || { mkdir -p /work && ln -s "$here" /work/main; }
for f in .gpu/bin/*.gz; do [[ -e $f ]] && gunzip -f "$f"; done
chmod +x .gpu/bin/*
run=.gpu/run.sh
tmp=$(mktemp -d)
export APERTURE_CACHE_DIR=$tmp/cache
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
date -u
scene=scenes/sampleScene.txt

echo "== throughput"
for kernel in generic specialized baked; do
  for i in 1 2 3 4 5; do
    timeout 60 $run aperture render $scene --spp 2048 --seed $i --kernel $kernel --quiet \
      -o "$tmp/s.exr" --stats "$tmp/s.json" || echo "render failed: $kernel"
    tr -d '\n' < "$tmp/s.json" | sed 's/  */ /g' >> "$out/throughput.jsonl"; echo >> "$out/throughput.jsonl"
  done
done
# Where shapes and materials are read (storage, uniform, shared): about 40 s in all (estimated
# from the H100 rates above and process start-up; not yet timed there).
for i in 1 2 3; do
  for kernel in generic specialized; do
    for geometry in storage uniform shared; do
      timeout 30 $run aperture render $scene --spp 1024 --seed $((100 + i)) --kernel $kernel \
        --geometry $geometry --quiet -o "$tmp/g.exr" --stats "$tmp/g.json" || echo "render failed: $kernel $geometry"
      tr -d '\n' < "$tmp/g.json" | sed 's/  */ /g' >> "$out/throughput.jsonl"; echo >> "$out/throughput.jsonl"
    done
  done
done
grep -o '"kernel_features": "[^"]*"\|"geometry": "[^"]*"\|"samples_per_second": [0-9.e+]*' "$out/throughput.jsonl" |
  paste - - -

echo "== reference and time to error"
timeout 120 $run aperture render $scene --spp 65536 --seed 1000003 --kernel baked --quiet \
  -o "$tmp/ref.exr" --stats "$tmp/ref.json"
grep -o '"seconds": [0-9.e+]*' "$tmp/ref.json"
echo "variant,spp,seconds,rel_mse" > "$out/time_error.csv"
variants=("megakernel-generic:--kernel generic" "megakernel-specialized:--kernel specialized"
          "megakernel-baked:--kernel baked"
          "wavefront-none:--integrator-impl wavefront --compaction none"
          "wavefront-atomic:--integrator-impl wavefront --compaction atomic"
          "wavefront-subgroup:--integrator-impl wavefront --compaction subgroup"
          "wavefront-scan:--integrator-impl wavefront --compaction scan")
for v in "${variants[@]}"; do
  name=${v%%:*}; flags=${v#*:}
  for spp in 8 32 128 512 2048; do
    for seed in 1 2; do
      timeout 60 $run aperture render $scene --spp $spp --seed $((seed * 7919 + spp)) $flags --quiet \
        -o "$tmp/t.exr" --stats "$tmp/t.json" || { echo "failed: $name $spp"; continue; }
      secs=$(grep -o '"seconds": [0-9.e+-]*' "$tmp/t.json" | head -1 | awk '{print $2}')
      rel=$($run aperture-compare "$tmp/t.exr" "$tmp/ref.exr" 2>&1 | awk '/^relMSE/{print $2}')
      echo "$name,$spp,$secs,$rel" >> "$out/time_error.csv"
    done
  done
done
cat "$out/time_error.csv"

echo "== tests"
{
  for t in render_tests mesh_render_tests validation_stress_tests validation_reintersect_tests \
           validation_render_tests validation_glsl_tests wavefront_tests multi_device_tests; do
    echo "== $t"
    timeout 150 $run $t --gtest_brief=1 2>&1 | tail -30
  done
} > "$out/tests.txt" 2>&1
grep -E "^== |PASSED|FAILED" "$out/tests.txt"

echo "== benchmarks"
# 64 spp per iteration: at 4 the H100 finishes the work in ~2 ms and the rows measured the
# per-render set-up instead (bench/results/h100_2026-12-14/README.md).
APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=64 timeout 200 $run aperture_bench \
  --benchmark_out="$out/megakernel.json" --benchmark_out_format=json --benchmark_min_time=0.1 \
  2>&1 | grep "^BM_" | awk '{print $1, $2, $3, $NF}'
# The sweep as before plus 6 rows of the material sort (about 20 s more; the sort's rows
# are named .../sort:bin/..., the many-material scene's .../materials/...).
wf_rows='^BM_(MegakernelRef|Wavefront/(none|atomic|subgroup|scan))/sample_(closed|open)/depth'
wf_rows+='|/(subgroup|scan)/(sort:bin/)?(sample_closed|materials)/depth:8'
APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=4 timeout 130 $run aperture_wavefront_bench --benchmark_filter="$wf_rows" \
  --benchmark_out="$out/wavefront.json" --benchmark_out_format=json --benchmark_repetitions=3 \
  --benchmark_min_time=0.2 2>&1 | grep -E "median" | awk '{print $1, $2, $3, $NF}'
timeout 120 $run aperture_mesh_bench --sizes 1000,10000,100000,1000000 --res 800 --spp 64 \
  --out "$out/mesh.jsonl" 2>&1 | tail -8
date -u
