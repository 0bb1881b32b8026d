#!/usr/bin/env bash
# Issue 20 on the GPU (written 2026-12-22): three builds of `aperture` against the ceiling
# kernel in one device call, interleaved, plus the drivers' register counts.
# Here, before the call:
#   bench/pack_gpu.sh build                           # .gpu: the new build (gzipped)
#   .gpu-base/bin/aperture.gz, .gpu-base/bin/aperture_mid.gz: the base and an intermediate
#   build's `aperture` (stripped, gzipped); .gpu-base/COMMITS names them;
#   .gpu-base/ceiling_host and pt.spv as bench/sessions/gpu_fold_session.sh says.
# There: BUDGET=540 bash bench/sessions/gpu_ceiling_session.sh; results in $OUT: throughput.txt,
# ceiling.json (BM_CeilingRatio with the drivers' statistics as counters), stats.txt (the
# megakernel's pipeline statistics), bit_identity.txt (mid against new), tests.txt, log.txt.
set -uo pipefail
out=${OUT:-/tmp/out}; mkdir -p "$out"
exec > >(tee "$out/log.txt") 2>&1
here=$PWD
for f in .gpu/bin/*.gz .gpu-base/bin/*.gz; do [ -e "$f" ] && gunzip -f "$f"; done
chmod +x .gpu/bin/* .gpu-base/bin/* .gpu-base/ceiling_host
cp .gpu-base/bin/aperture .gpu/bin/aperture_base
cp .gpu-base/bin/aperture_mid .gpu/bin/aperture_mid
cp .gpu-base/ceiling_host .gpu/bin/ceiling_host
echo "builds: $(cat .gpu-base/COMMITS); new $(cat .gpu/COMMIT)"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader; date -u
export APERTURE_CACHE_DIR=$(mktemp -d)
run=.gpu/run.sh
s=scenes/sampleScene.txt
end=$(( $(date +%s) + ${BUDGET:-540} ))
cap() { local left=$(( end - $(date +%s) - 5 )); [ "$left" -lt "$1" ] && echo $(( left > 1 ? left : 1 )) || echo "$1"; }
rate() { grep -o '"samples_per_second": [0-9.e+]*' "$1" | awk '{print $2}'; }
echo "== throughput: sample scene 800x800 depth 8 1024 spp (baked), interleaved, + ceiling"
for i in 1 2 3; do
  for v in aperture_base aperture_mid aperture; do
    timeout $(cap 40) $run $v render $s --spp 1024 --seed $i --kernel baked --quiet -o /tmp/t.exr --stats /tmp/t.json &&
      echo "$v sample $(rate /tmp/t.json)" >> "$out/throughput.txt"
    timeout $(cap 40) $run $v render bench/scenes/ceiling_cornell.txt --res 800x800 --spp 1024 --seed $i --kernel baked --quiet -o /tmp/t.exr --stats /tmp/t.json &&
      echo "$v cornell $(rate /tmp/t.json)" >> "$out/throughput.txt"
  done
  timeout $(cap 40) $run aperture render $s --spp 1024 --seed $i --kernel baked --geometry uniform --quiet -o /tmp/t.exr --stats /tmp/t.json &&
    echo "aperture+uniform sample $(rate /tmp/t.json)" >> "$out/throughput.txt"
  timeout $(cap 40) $run ceiling_host 800 800 1024 8 .gpu-base/pt.spv 2>&1 | grep "samples/s(gpu)" | sed 's/^/ceiling /' >> "$out/throughput.txt"
done
cat "$out/throughput.txt"
echo "== ceiling ratio row (new build), with the drivers' statistics"
APERTURE_CEILING_SPV=$here/.gpu-base/pt.spv APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=64 timeout $(cap 90) $run aperture_bench \
  --benchmark_filter=BM_CeilingRatio --benchmark_repetitions=3 --benchmark_out="$out/ceiling.json" \
  --benchmark_out_format=json 2>&1 | grep -E "median" | head -4
echo "== pipeline statistics (megakernel test)"
timeout $(cap 60) $run megakernel_tests --gtest_filter='MegakernelRenderer.PipelineStatistics*' 2>&1 | tee "$out/stats.txt" | tail -30
echo "== bit identity (mid against new)"
printf '#!/bin/bash\nexec %s/.gpu/run.sh aperture_mid "$@"\n' "$here" > /tmp/mid
printf '#!/bin/bash\nexec %s/.gpu/run.sh aperture "$@"\n' "$here" > /tmp/new
chmod +x /tmp/mid /tmp/new
timeout $(cap 150) bash validation/bit_identity.sh /tmp/mid /tmp/new > "$out/bit_identity.txt" 2>&1; tail -4 "$out/bit_identity.txt"
echo "== tests"
for t in megakernel_tests wavefront_tests render_tests renderer_tests validation_glsl_tests; do
  echo "-- $t"; timeout $(cap 80) $run $t --gtest_brief=1 --gtest_filter=-Medium.Pr13SubsurfaceSceneAgreesWithMitsuba 2>&1 | tail -8
done > "$out/tests.txt" 2>&1
grep -E "^-- |PASSED|FAILED" "$out/tests.txt"
date -u
