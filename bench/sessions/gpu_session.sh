#!/usr/bin/env bash
# Everything the GPU machine is for, in one call (device time is scarce), over a packed build:
#   bench/pack_gpu.sh build        # here: strips, packs and compresses the binaries into .gpu
#   bash bench/sessions/gpu_session.sh      # there, carrying .gpu
# Results in $OUT (at most 8 files come back):
#   throughput.jsonl  sample scene 800x800 depth 8, 2 interleaved rounds x 1024 spp of each
#                     kernel build x --regenerate off|on, and x --geometry uniform|shared
#   time_error.csv    variant, spp, seconds, relMSE against a 65536-spp reference (800x800)
#   tests.txt         the render, wavefront and numeric test suites on the real GPU
#   megakernel.json   Google Benchmark: regeneration and placement rows, the baked kernel's
#                     depth sweep (closed/open), material-table sizes
#   wavefront.json    wavefront vs megakernel; the material sort (sort:bin) at depth 8 for
#                     subgroup and scan on the sample and scenes/materials.txt
#   mesh.jsonl        mesh scale (1k..1M triangles)
#   fold.json         (section "fold", not in the default list) every row of
#                     aperture_wavefront_bench: both integrators by GPU timestamps, compaction
#                     none|atomic|subgroup|scan x material sort, geometry storage|uniform|
#                     shared, kernel generic|specialized|baked, the sample scene closed and
#                     open at depth 1/8/32, scenes/materials.txt and a 100k-triangle mesh scene
#                     at depth 8:  SECTIONS="fold" bash bench/sessions/gpu_session.sh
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

# Sections run in order of what is least known; each is time-boxed so that one device call
# (600 s) finishes them: SECTIONS (default "throughput error tests bench mesh") picks some.
sections=${SECTIONS:-throughput error tests bench mesh}
on() { [[ " $sections " == *" $1 "* ]]; }
stamp() { echo "-- $(date -u +%T) $*"; }
jsonl() { tr -d '\n' < "$1" | sed 's/  */ /g' >> "$out/throughput.jsonl"; echo >> "$out/throughput.jsonl"; }

if on throughput; then
  stamp "throughput"
  # Two interleaved rounds, 1024 spp at 800x800 depth 8: each kernel build with path
  # regeneration on and off, then the geometry placements (regeneration as auto picks it).
  for i in 1 2; do
    for kernel in generic specialized baked; do
      for regen in off on; do
        timeout 30 $run aperture render $scene --spp 1024 --seed $i --kernel $kernel --regenerate $regen \
          --quiet -o "$tmp/s.exr" --stats "$tmp/s.json" && jsonl "$tmp/s.json" || echo "failed: $kernel $regen"
      done
      for geometry in uniform shared; do
        timeout 30 $run aperture render $scene --spp 1024 --seed $((100 + i)) --kernel $kernel \
          --geometry $geometry --quiet -o "$tmp/g.exr" --stats "$tmp/g.json" && jsonl "$tmp/g.json" ||
          echo "failed: $kernel $geometry"
      done
    done
  done
  grep -o '"kernel": "[^"]*"\|"geometry": "[^"]*"\|"regenerate_paths": [a-z]*\|"samples_per_second": [0-9.e+]*' \
    "$out/throughput.jsonl" | paste - - - -
fi

if on error; then
  stamp "reference and time to error"
  timeout 60 $run aperture render $scene --spp 65536 --seed 1000003 --kernel baked --quiet \
    -o "$tmp/ref.exr" --stats "$tmp/ref.json"
  grep -o '"seconds": [0-9.e+]*' "$tmp/ref.json"
  echo "variant,spp,seconds,rel_mse" > "$out/time_error.csv"
  variants=("megakernel-generic:--kernel generic"
            "megakernel-baked:--kernel baked"
            "megakernel-baked-noregen:--kernel baked --regenerate off"
            "megakernel-baked-uniform:--kernel baked --geometry uniform"
            "wavefront-subgroup:--integrator-impl wavefront --compaction subgroup"
            "wavefront-subgroup-sort:--integrator-impl wavefront --compaction subgroup --material-sort bin")
  for v in "${variants[@]}"; do
    name=${v%%:*}; flags=${v#*:}
    for spp in 8 64 512 2048; do
      for seed in 1 2; do
        timeout 30 $run aperture render $scene --spp $spp --seed $((seed * 7919 + spp)) $flags --quiet \
          -o "$tmp/t.exr" --stats "$tmp/t.json" || { echo "failed: $name $spp"; continue; }
        secs=$(grep -o '"seconds": [0-9.e+-]*' "$tmp/t.json" | head -1 | awk '{print $2}')
        rel=$($run aperture-compare "$tmp/t.exr" "$tmp/ref.exr" 2>&1 | awk '/^relMSE/{print $2}')
        echo "$name,$spp,$secs,$rel" >> "$out/time_error.csv"
      done
    done
  done
  cat "$out/time_error.csv"
fi

if on tests; then
  stamp "tests"
  {
    for t in render_tests megakernel_tests renderer_tests wavefront_tests validation_render_tests validation_glsl_tests; do
      echo "== $t"
      timeout 90 $run $t --gtest_brief=1 2>&1 | tail -30
    done
  } > "$out/tests.txt" 2>&1
  grep -E "^== |PASSED|FAILED" "$out/tests.txt"
fi

if on bench; then
  stamp "benchmarks"
  # 64 spp per iteration: at 4 the GPU finishes the work in ~2 ms and the rows measured the
  # per-render set-up instead (bench/results/h100_2026-12-14/README.md).
  mk_rows='regenerate:|geometry:|^BM_Megakernel/baked/sample_(closed|open)/depth|materials:'
  APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=64 timeout 120 $run aperture_bench --benchmark_filter="$mk_rows" \
    --benchmark_out="$out/megakernel.json" --benchmark_out_format=json --benchmark_min_time=0.1 \
    2>&1 | grep "^BM_" | awk '{print $1, $2, $3, $NF}'
  # The material sort against the unsorted queue, and the wavefront against the megakernel.
  wf_rows='^BM_(MegakernelRef|Wavefront/(none|subgroup))/sample_(closed|open)/depth:8'
  wf_rows+='|/(subgroup|scan)/(sort:bin/)?(sample_closed|materials)/depth:8'
  APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=16 timeout 100 $run aperture_wavefront_bench --benchmark_filter="$wf_rows" \
    --benchmark_out="$out/wavefront.json" --benchmark_out_format=json --benchmark_repetitions=3 \
    --benchmark_min_time=0.1 2>&1 | grep -E "median" | awk '{print $1, $2, $3, $NF}'
fi

if on fold; then
  stamp "fold: wavefront and megakernel, one path step, GPU time"
  APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=16 timeout 500 $run aperture_wavefront_bench \
    --benchmark_out="$out/fold.json" --benchmark_out_format=json --benchmark_repetitions=3 \
    --benchmark_min_time=0.1 2>&1 | grep -E "median" | awk '{print $1, $2, $3, $NF}'
fi

if on mesh; then
  stamp "mesh"
  timeout 90 $run aperture_mesh_bench --sizes 1000,100000,1000000 --res 800 --spp 16 \
    --out "$out/mesh.jsonl" 2>&1 | tail -8
fi
stamp "end"
