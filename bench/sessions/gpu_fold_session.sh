#!/usr/bin/env bash
# The H100 run the second wave still owes (written 2026-12-16, when no GPU machine could be
# started): the fold, the perf steps and the samplers on the real GPU, in one device call.
# Here, before the call:
#   bench/pack_gpu.sh build                       # .gpu: the current binaries (gzipped)
#   mkdir -p .gpu-base/bin; echo COMMIT > .gpu-base/COMMIT       # optional: a base build to
#   cp <base build>/tracer/cli/aperture .gpu-base/bin/aperture; gzip .gpu-base/bin/aperture
#   g++ -O2 -std=c++17 ../shared/reference/ceiling/host.cpp -o .gpu-base/ceiling_host -lvulkan \
#       -static-libstdc++ -static-libgcc
#   glslangValidator -V ../shared/reference/ceiling/pt.comp -o .gpu-base/pt.spv
#   (.gpu and .gpu-base are in .gitignore; carry both)
# There: bash bench/sessions/gpu_fold_session.sh; results in $OUT: throughput.txt (base vs new megakernel,
# the wavefront, the ceiling; interleaved), ceiling.json (BM_CeilingRatio), fold.json (every
# aperture_wavefront_bench row, GPU time), samplers.csv (relMSE per sampler x light sampling
# against independent at 65536 spp; that reference as sample_ref_800_65536.exr.gz), tests.txt, log.txt. Sections are time-boxed to end in 600 s.
set -uo pipefail
out=${OUT:-/tmp/out}; mkdir -p "$out"
exec > >(tee "$out/log.txt") 2>&1
here=$PWD
for f in .gpu/bin/*.gz .gpu-base/bin/*.gz; do [ -e "$f" ] && gunzip -f "$f"; done
chmod +x .gpu/bin/* .gpu-base/ceiling_host
cp .gpu-base/ceiling_host .gpu/bin/ceiling_host
# The base binary is optional: without it the call measures the new build alone (no before /
# after rows, no bit-identity section).
versions=aperture
if [ -e .gpu-base/bin/aperture ]; then
  chmod +x .gpu-base/bin/aperture; cp .gpu-base/bin/aperture .gpu/bin/aperture_base
  versions="aperture_base aperture"
fi
echo "base $(cat .gpu-base/COMMIT 2>/dev/null || echo none) new $(cat .gpu/COMMIT)"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader; date -u
export APERTURE_CACHE_DIR=$(mktemp -d)
run=.gpu/run.sh
printf '#!/bin/bash\nexec %s/.gpu/run.sh aperture_base "$@"\n' "$here" > /tmp/before
printf '#!/bin/bash\nexec %s/.gpu/run.sh aperture "$@"\n' "$here" > /tmp/after
chmod +x /tmp/before /tmp/after
s=scenes/sampleScene.txt
# One budget for the whole call (BUDGET seconds, default 540): each section's timeout is capped
# by what is left, and the sections run in the order of what the issues need most.
end=$(( $(date +%s) + ${BUDGET:-540} ))
cap() { local left=$(( end - $(date +%s) - 5 )); [ "$left" -lt "$1" ] && echo $(( left > 1 ? left : 1 )) || echo "$1"; }
echo "== throughput: sample 800x800 depth 8 1024 spp, interleaved, + ceiling"
for i in 1 2 3; do
  for k in baked specialized generic; do
    for v in $versions; do
      timeout $(cap 40) $run $v render $s --spp 1024 --seed $i --kernel $k --quiet -o /tmp/t.exr --stats /tmp/t.json &&
        echo "$v $k $(grep -o '"samples_per_second": [0-9.e+]*' /tmp/t.json) $(grep -o '"gpu_seconds": [0-9.e+]*' /tmp/t.json)" >> "$out/throughput.txt"
    done
  done
  for f in "--compaction subgroup" "--compaction subgroup --material-sort bin"; do
    timeout $(cap 40) $run aperture render $s --spp 1024 --seed $i --integrator-impl wavefront $f --quiet -o /tmp/t.exr --stats /tmp/t.json &&
      echo "wavefront $f $(grep -o '"samples_per_second": [0-9.e+]*' /tmp/t.json) $(grep -o '"gpu_seconds": [0-9.e+]*' /tmp/t.json)" >> "$out/throughput.txt"
  done
  timeout $(cap 40) $run ceiling_host 800 800 1024 8 .gpu-base/pt.spv 2>&1 | grep -i "samples" | sed 's/^/ceiling /' >> "$out/throughput.txt"
done
cat "$out/throughput.txt"
echo "== ceiling ratio row"
APERTURE_CEILING_SPV=$here/.gpu-base/pt.spv APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=64 timeout $(cap 90) $run aperture_bench \
  --benchmark_filter=BM_CeilingRatio --benchmark_repetitions=3 --benchmark_out="$out/ceiling.json" \
  --benchmark_out_format=json 2>&1 | grep -E "median|ratio" | head -8
if $run aperture render --help 2>&1 | grep -q -- --sampler; then
  echo "== samplers: relMSE against independent 65536 spp, 800x800"
  timeout $(cap 60) $run aperture render $s --spp 65536 --seed 1000003 --quiet -o /tmp/ref.exr --stats /tmp/ref.json
  # The reference travels back (gzipped, under the 16 MiB a file) for lavapipe's time to 1e-3.
  gzip -c /tmp/ref.exr > "$out/sample_ref_800_65536.exr.gz"; cp /tmp/ref.json "$out/sample_ref.json"
  echo "sampler,light,spp,seconds,rel_mse" > "$out/samplers.csv"
  for v in "independent area" "sobol solid-angle" "stratified solid-angle" "independent solid-angle"; do
    set -- $v
    for spp in 16 64 256 1024 4096; do
      timeout $(cap 40) $run aperture render $s --spp $spp --seed 7 --sampler $1 --light-sampling $2 --quiet -o /tmp/t.exr --stats /tmp/t.json || continue
      secs=$(grep -o '"seconds": [0-9.e+-]*' /tmp/t.json | head -1 | awk '{print $2}')
      rel=$($run aperture-compare /tmp/t.exr /tmp/ref.exr 2>&1 | awk '/^relMSE/{print $2}')
      echo "$1,$2,$spp,$secs,$rel" >> "$out/samplers.csv"
    done
  done
  cat "$out/samplers.csv"
fi
echo "== fold bench (GPU time)"
APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=16 timeout $(cap 200) $run aperture_wavefront_bench \
  --benchmark_out="$out/fold.json" --benchmark_out_format=json --benchmark_repetitions=2 \
  --benchmark_min_time=0.05 2>&1 | grep -E "median" | awk '{print $1, $2, $3, $NF}'
if [ "$versions" != aperture ]; then
  echo "== bit identity (megakernel, before vs after)"
  timeout $(cap 120) bash validation/bit_identity.sh /tmp/before /tmp/after | tail -27
fi
echo "== tests"
for t in wavefront_tests megakernel_tests renderer_tests render_tests validation_glsl_tests; do
  echo "-- $t"; timeout $(cap 80) $run $t --gtest_brief=1 2>&1 | tail -8
done > "$out/tests.txt" 2>&1
grep -E "^-- |PASSED|FAILED" "$out/tests.txt"
date -u
