#!/usr/bin/env bash
# Register experiments: BM_CeilingRatio (800x800, 1024 spp, 3 repetitions) of the new build
# and of three scratch variants, two interleaved rounds, with the driver's statistics.
set -uo pipefail
out=${OUT:-/tmp/out}; mkdir -p "$out"
exec > >(tee "$out/log.txt") 2>&1
g=$PWD/.gpu-var
for f in $g/bin/*.gz; do gunzip -f "$f"; done; chmod +x $g/bin/*
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader; date -u
export APERTURE_CACHE_DIR=$(mktemp -d)
[ -e /work/wt-perf ] || { mkdir -p /work && ln -s "$PWD" /work/wt-perf; }
for r in 1 2; do
  for v in aperture_bench aperture_bench_noshadow aperture_bench_noprevpoint aperture_bench_r1; do
    echo "== $v round $r"
    APERTURE_CEILING_SPV=$g/pt.spv APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=1024 timeout 100 $g/run.sh $v \
      --benchmark_filter=BM_CeilingRatio --benchmark_repetitions=3 --benchmark_out=$out/${v}_$r.json \
      --benchmark_out_format=json 2>&1 | grep median | grep -oE "BM_CeilingRatio/[a-z_]+|aperture_over_ceiling=[0-9.]+|aperture_register_count=[0-9]+|aperture_samples_per_second=[0-9.]+G|ceiling_samples_per_second=[0-9.]+G" | paste -sd' '
  done
done
echo "== a megakernel row with its statistics"
APERTURE_BENCH_RES=800 APERTURE_BENCH_SPP=256 timeout 60 $g/run.sh aperture_bench --benchmark_filter='BM_Megakernel/(defaults/sample_closed|baked/sample_closed/depth:8)$' --benchmark_out=$out/megakernel_rows.json --benchmark_out_format=json 2>&1 | tail -3
date -u
