#!/usr/bin/env bash
# Instructions lavapipe executes for (SPP_B - SPP_A) samples per pixel of SCENE at 64x64, with
# any extra `aperture render` flags: a load-independent way to compare kernels on this noisy
# 2-core machine (bench/NOTES.md). The first run warms Mesa's shader cache under valgrind
# (its key differs there); set-up and JIT cancel in the difference. `--batch-seconds 1e6` fixes
# the batch sizes (1, 2, 4, ... spp, whatever the load), so two runs of one build count the same.
#   bench/kernel_callgrind.sh scenes/sampleScene.txt 2 10 --kernel baked
# APERTURE (default build/aperture) names the binary.
set -euo pipefail
[[ $# -ge 3 ]] || { echo "usage: $0 SCENE SPP_A SPP_B [render flags]" >&2; exit 2; }
scene=$1 a=$2 b=$3
shift 3
bin=${APERTURE:-build/aperture}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {
  LP_NUM_THREADS=0 valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" render "$scene" \
    --spp "$1" --res 64x64 -o "$tmp/out.exr" --quiet --batch-seconds 1e6 "${@:2}" 2>&1 |
    awk '/refs/ {gsub(",", "", $4); print $4}'
}
run 1 "$@" >/dev/null
x=$(run "$a" "$@")
y=$(run "$b" "$@")
echo "$(basename "$scene") $* : $(( (y - x) / 1000000 )) M instructions for $((b - a)) spp at 64x64"
