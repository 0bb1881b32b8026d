#!/usr/bin/env bash
# One device call (run from the repository root, carry .gpu packed by
# `validation/gpu_validation.sh --pack build` plus adaptive_sampling_tests stripped and gzipped
# into .gpu/bin): adaptive sampling's tests, --light-sampling area/solid-angle/mixed by error
# per second, time to relMSE 1e-3 with and without --adaptive, then the whole validation suite.
# Writes $OUT/*.txt, *.md, *.json and val.tgz (the validation logs). Each step has its own time
# limit so a slow one cannot take the suite's time.
set -uo pipefail
out=${OUT:-out/session}
mkdir -p "$out" /work
[[ -e /work/main ]] || ln -s "$PWD" /work/main
for f in .gpu/bin/*.gz; do gunzip -f "$f"; done
chmod +x .gpu/bin/*
export APERTURE_CACHE_DIR=$(mktemp -d) PYTHONPATH=$PWD/python
{ nvidia-smi --query-gpu=name,driver_version --format=csv,noheader; date -u; cat .gpu/COMMIT; } \
  | tee "$out/device.txt"
timeout 60 .gpu/run.sh adaptive_sampling_tests --gtest_brief=1 2>&1 | tail -3 | tee "$out/adaptive_tests.txt"
timeout 100 bench/light_sampling_efficiency.sh render ".gpu/run.sh aperture" /tmp/lse 512x512 1024 2 \
  && bench/light_sampling_efficiency.sh pairs /tmp/lse ".gpu/run.sh aperture" | tee "$out/light_sampling.md"
timeout 200 python3 -m aperture_tools.experiments.time_to_error scenes/sampleScene.txt \
  --reference /tmp/ref.exr --reference-spp 65536 --res 800x800 --spp 256,1024,4096 --target 1e-3 \
  --repeat 3 --variant independent/area --variant independent/area/adaptive \
  --variant independent/mixed --variant independent/mixed/adaptive \
  --aperture ".gpu/run.sh aperture" --json "$out/tte_adaptive.json" --work /tmp/tte 2>&1 \
  | tail -20 | tee "$out/tte_adaptive.txt"
mkdir -p /tmp/val
OUT=/tmp/val timeout 280 bash validation/gpu_validation.sh > /tmp/val/console.txt 2>&1
cp /tmp/val/gpu_validation_summary.txt "$out/" 2>/dev/null
tail -15 /tmp/val/gpu_validation_summary.txt
tar czf "$out/val.tgz" -C /tmp val 2>/dev/null
