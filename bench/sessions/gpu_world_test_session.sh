#!/usr/bin/env bash
# One device call: the base build (BASE), the new one (COMMIT) and any variant binaries
# (.gpu-var/bin/aperture_*) against the ceiling kernel, interleaved; BM_CeilingRatio with the
# driver's statistics (registers); time to relMSE 1e-3 on the sample scene (TTE=1); the GPU
# tests. Pack here, into .gpu-var (ignored; carry it):
#   ../shared/gpu/pack.sh .gpu-var build/aperture build/bench/aperture_bench \
#     build/tracer/renderers/megakernel/megakernel_tests build/validation/validation_glsl_tests
#   cp BASE_BUILD/tracer/cli/aperture .gpu-var/bin/aperture_base   # and variants: aperture_NAME
#   g++ -O2 -std=c++17 ../shared/reference/ceiling/host.cpp -o .gpu-var/bin/ceiling_host -lvulkan \
#     -static-libstdc++ -static-libgcc
#   glslangValidator -V ../shared/reference/ceiling/pt.comp -o .gpu-var/pt.spv
#   strip and gzip .gpu-var/bin/*; copy python/aperture_tools to .gpu-var/python/ and the two
#   scenes to .gpu-var/scenes/ (sampleScene.txt, bench/ceiling_cornell.txt); this script to
#   .gpu-var/session.sh; echo COMMIT > .gpu-var/COMMIT; echo BASE > .gpu-var/BASE
# There: BUDGET=450 bash .gpu-var/session.sh; results in $OUT.
set -uo pipefail
out=${OUT:-/tmp/out}; mkdir -p "$out"
exec > >(tee "$out/log.txt") 2>&1
g=$PWD/.gpu-var
for f in $g/bin/*.gz; do [ -e "$f" ] && gunzip -f "$f"; done
chmod +x $g/bin/*
run=$g/run.sh
echo "base $(cat $g/BASE) new $(cat $g/COMMIT) tree $(git rev-parse --short HEAD 2>/dev/null) $(git branch --show-current 2>/dev/null)"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader; date -u
export APERTURE_CACHE_DIR=$(mktemp -d)
# the test binaries name scenes under their source folder
[ -e /work/wt-perf ] || { mkdir -p /work && ln -s "$PWD" /work/wt-perf; }
s=$g/scenes/sampleScene.txt; c=$g/scenes/bench/ceiling_cornell.txt
end=$(( $(date +%s) + ${BUDGET:-420} ))
cap() { local left=$(( end - $(date +%s) - 5 )); [ "$left" -lt "$1" ] && echo $(( left > 1 ? left : 1 )) || echo "$1"; }
# The ceiling kernel samples its light by area: compare the estimator that does the same on box
# lights (mixed; the GPUs' default became solid-angle on 2026-12-25, sixth session).
ls="--light-sampling mixed"
rate() { grep -o '"samples_per_second": [0-9.e+]*' "$1" | awk '{print $2}'; }
# warm the kernels (compile) once
variants=$(cd $g/bin && ls aperture aperture_* | grep -v aperture_bench | tr '\n' ' ')
echo "variants: $variants"
for v in $variants; do for sc in $s $c; do timeout 60 $run $v render $sc --res 800x800 --spp 16 --kernel baked $ls --quiet -o /tmp/w.exr; done; done
echo "== throughput 800x800 depth 8 1024 spp baked, 3 interleaved rounds + ceiling"
for i in 1 2 3; do
  for v in $variants; do
    timeout $(cap 40) $run $v render $s --res 800x800 --spp 1024 --seed $i --kernel baked $ls --quiet -o /tmp/t.exr --stats /tmp/t.json && echo "$v sample $(rate /tmp/t.json)" >> $out/throughput.txt
    timeout $(cap 40) $run $v render $c --res 800x800 --spp 1024 --seed $i --kernel baked $ls --quiet -o /tmp/t.exr --stats /tmp/t.json && echo "$v cornell $(rate /tmp/t.json)" >> $out/throughput.txt
  done
  timeout $(cap 40) $run ceiling_host 800 800 1024 8 $g/pt.spv 2>&1 | grep "samples/s(gpu)" | sed 's/^/ceiling /' >> $out/throughput.txt
done
cat $out/throughput.txt
echo "== BM_CeilingRatio (new), driver statistics"
APERTURE_CEILING_SPV=$g/pt.spv APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=${BENCH_SPP:-64} timeout $(cap 90) $run aperture_bench --benchmark_filter=BM_CeilingRatio --benchmark_repetitions=3 --benchmark_out=$out/ceiling.json --benchmark_out_format=json 2>&1 | grep -E "median"
echo "== pipeline statistics"
timeout $(cap 40) $run megakernel_tests --gtest_filter='*PipelineStatistics*' 2>&1 | tail -25 > $out/stats.txt; cat $out/stats.txt
echo "== baked vs specialized (new), 64x64 4 spp: pixel bytes"
for k in baked specialized generic; do timeout $(cap 30) $run aperture render $s --res 64x64 --spp 4 --seed 7 --kernel $k $ls --quiet -o /tmp/k_$k.exr; done
python3 - <<'PY'
import struct
def px(p):
    b=open(p,'rb').read(); i=8
    while b[i]!=0:
        te=b.index(0,b.index(0,i)+1); i=te+5+struct.unpack_from('<i',b,te+1)[0]
    return b[struct.unpack_from('<Q',b,i+1)[0]:]
a=px('/tmp/k_baked.exr')
for k in ('specialized','generic'): print('baked vs', k, 'same' if a==px('/tmp/k_%s.exr'%k) else 'DIFF')
PY
if [ "${TTE:-1}" = 1 ]; then
  echo "== time to relMSE 1e-3, sample scene 800x800"
  export PYTHONPATH=$g/python PYTHONUNBUFFERED=1
  timeout $(cap 60) $run aperture render $s --res 800x800 --spp 65536 --seed 1000003 --kernel baked $ls --quiet -o /tmp/ref.exr --stats /tmp/ref.json; echo "reference $(rate /tmp/ref.json)"
  timeout $(cap 120) python3 -m aperture_tools.experiments.time_to_error $s --reference /tmp/ref.exr --res 800x800 --spp 256,1024,4096 --aperture "$run aperture" --json $out/tte.json --work /tmp/tte
  timeout $(cap 40) python3 -m aperture_tools.experiments.time_to_error $s --reference /tmp/ref.exr --res 800x800 --spp 256,1024,4096 --variant independent/area --aperture "$run aperture_base" --json $out/tte_base.json --work /tmp/tteb
fi
echo "== GPU tests"
# The summary lines and every test that did not pass (brief output names only those).
keep='^\[ +(FAILED|SKIPPED|PASSED) +\]|tests? from .* ran|Failure|Skipped'
timeout $(cap 120) $run validation_glsl_tests --gtest_brief=1 2>&1 | grep -E "$keep" > $out/tests.txt
timeout $(cap 150) $run megakernel_tests --gtest_brief=1 2>&1 | grep -E "$keep" >> $out/tests.txt
cat $out/tests.txt
date -u
