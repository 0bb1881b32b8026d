#!/usr/bin/env bash
# Runs on the GPU machine over a packed build (.gpu, see ../shared/gpu/README.md):
# the GPU tests of the renderer, the sample scene five times for a median, a long render of
# it and of the depth-of-field scene. Writes into $OUT: sample.png, dof.png, stats.json
# (every run's stats, one JSON document per line).
set -uo pipefail
out=${OUT:-out/gpu}
tmp=$(mktemp -d)
mkdir -p "$out"
run=.gpu/run.sh
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader || true
$run aperture list-devices
$run megakernel_tests --gtest_filter='MegakernelRenderer.*' 2>&1 | tail -15
for i in 1 2 3 4 5; do
  $run aperture render scenes/sampleScene.txt --spp 2048 --seed $i --quiet \
    -o "$tmp/sample_$i.exr" --stats "$tmp/sample_$i.json"
done
$run aperture render scenes/sampleScene.txt --spp 16384 --quiet -o "$out/sample.png" --stats "$tmp/sample_long.json"
$run aperture render scenes/dofScene.txt --spp 16384 --quiet -o "$out/dof.png" --stats "$tmp/dof.json"
for f in "$tmp"/*.json; do tr -d '\n' < "$f" | sed 's/  */ /g'; echo; done > "$out/stats.json"
grep -o '"scene":"[^"]*"\|"spp":[0-9]*\|"samples_per_second":[0-9.e+]*' "$out/stats.json" | paste - - -
