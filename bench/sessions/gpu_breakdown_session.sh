#!/usr/bin/env bash
# Issue 20's break-down on the GPU (written 2026-12-22): the baked megakernel of the sample
# scene with one part removed (or doubled) at a time, as the lavapipe table in bench/NOTES.md.
# Each variant is a SPIR-V file that /work/variants/make.sh-style scripting compiled from an
# edited shader and stored under the unmodified kernel's cache key, in .gpu-var/NAME/kernels/;
# with APERTURE_CACHE_DIR pointing there the binary runs the variant (the driver compiles it).
# "unmodified" must give the normal run's pixels (checked: MSE 0), the others other pixels.
# There: bash bench/sessions/gpu_breakdown_session.sh; results in $OUT: breakdown.txt, log.txt.
set -uo pipefail
out=${OUT:-/tmp/out}; mkdir -p "$out"
exec > >(tee "$out/log.txt") 2>&1
here=$PWD
for f in .gpu/bin/*.gz; do [ -e "$f" ] && gunzip -f "$f"; done
chmod +x .gpu/bin/* .gpu-base/ceiling_host
cp .gpu-base/ceiling_host .gpu/bin/ceiling_host
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader; date -u; cat .gpu/COMMIT
run=.gpu/run.sh
s=scenes/sampleScene.txt
end=$(( $(date +%s) + ${BUDGET:-400} ))
cap() { local left=$(( end - $(date +%s) - 5 )); [ "$left" -lt "$1" ] && echo $(( left > 1 ? left : 1 )) || echo "$1"; }
rate() { grep -o '"samples_per_second": [0-9.e+]*' "$1" | awk '{print $2}'; }
APERTURE_CACHE_DIR=$(mktemp -d) $run aperture render $s --spp 64 --seed 1 --kernel baked --quiet -o /tmp/normal.exr
for v in $(ls .gpu-var); do
  d=$(mktemp -d); cp -r .gpu-var/$v/kernels $d/
  APERTURE_CACHE_DIR=$d timeout $(cap 40) $run aperture render $s --spp 64 --seed 1 --kernel baked --quiet -o /tmp/v.exr
  echo "$v mse_vs_normal $($run aperture-compare /tmp/v.exr /tmp/normal.exr 2>&1 | awk '/^MSE/{print $2}')"
done
for i in 1 2 3; do
  for v in $(ls .gpu-var); do
    d=$(mktemp -d); cp -r .gpu-var/$v/kernels $d/
    APERTURE_CACHE_DIR=$d timeout $(cap 40) $run aperture render $s --spp 1024 --seed $i --kernel baked --quiet -o /tmp/t.exr --stats /tmp/t.json &&
      echo "$v $(rate /tmp/t.json) rays_per_sample $(grep -o '"rays_per_sample": [0-9.e+]*' /tmp/t.json | awk '{print $2}')" >> "$out/breakdown.txt"
  done
  timeout $(cap 40) $run ceiling_host 800 800 1024 8 .gpu-base/pt.spv 2>&1 | grep "samples/s(gpu)" | sed 's/^/ceiling /' >> "$out/breakdown.txt"
done
cat "$out/breakdown.txt"
date -u
