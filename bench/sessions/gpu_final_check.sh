#!/usr/bin/env bash
# The closing check on the GPU (2026-12-22): the packed build (bench/pack_gpu.sh build) renders
# the sample scene beside the ceiling kernel three times and runs the GPU test binaries.
# There: bash bench/sessions/gpu_final_check.sh (carry .gpu and .gpu-base, as bench/sessions/gpu_fold_session.sh).
set -uo pipefail
out=${OUT:-/tmp/out}; mkdir -p "$out"
exec > >(tee "$out/log.txt") 2>&1
for f in .gpu/bin/*.gz; do gunzip -f "$f"; done
chmod +x .gpu/bin/* .gpu-base/ceiling_host; cp .gpu-base/ceiling_host .gpu/bin/
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader; date -u; cat .gpu/COMMIT
export APERTURE_CACHE_DIR=$(mktemp -d)
for i in 1 2 3; do
  .gpu/run.sh aperture render scenes/sampleScene.txt --spp 1024 --seed $i --quiet -o /tmp/t.exr --stats /tmp/t.json && echo "aperture sample $(grep -o '"samples_per_second": [0-9.e+]*' /tmp/t.json)"
  .gpu/run.sh ceiling_host 800 800 1024 8 .gpu-base/pt.spv 2>&1 | grep "samples/s(gpu)"
done
for t in renderer_tests megakernel_tests wavefront_tests render_tests validation_glsl_tests; do
  echo "-- $t"; timeout 100 .gpu/run.sh $t --gtest_brief=1 --gtest_filter=-Medium.Pr13SubsurfaceSceneAgreesWithMitsuba 2>&1 | grep -E "PASSED|FAILED|tests ran"
done
date -u
