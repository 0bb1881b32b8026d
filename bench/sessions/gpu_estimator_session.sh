#!/usr/bin/env bash
# One device call (repository root; carry .gpu-var packed by ../shared/gpu/pack.sh with the
# aperture builds named in BUILDS and the test binaries named in TESTS, stripped and gzipped
# into .gpu-var/bin): the cheaper solid-angle and sobol estimators of 2026-12-25 against main.
#   1. samples per second of each build, sample scene, 800x800, 1024 spp, VARIANTS, ROUNDS
#      interleaved rounds (rates.csv);
#   2. time to relMSE 1e-3 with the build TTE_BUILD for TTE_VARIANTS, TTE_REPEAT runs each
#      (tte.json, tte.txt);
#   3. bench/light_sampling_efficiency.sh with TTE_BUILD, 512x512, 1024 spp, two seeds
#      (light_sampling.md; LIGHT_SAMPLING_TABLE=0 leaves it out);
#   4. the test binaries of TESTS with GTEST filters of FILTERS (tests.txt).
# Each step has its own time limit so a slow one cannot take the others' time.
set -uo pipefail
out=${OUT:-out/session}
rounds=${ROUNDS:-2}
builds=${BUILDS:-base final}
variants=${VARIANTS:-independent/area independent/solid-angle sobol/area sobol/solid-angle}
mkdir -p "$out" /work
[[ -e /work/main ]] || ln -s "$PWD" /work/main
for f in .gpu-var/bin/*.gz; do gunzip -f "$f"; done
chmod +x .gpu-var/bin/*
export APERTURE_CACHE_DIR=$(mktemp -d) PYTHONPATH=$PWD/python
{ nvidia-smi --query-gpu=name,driver_version --format=csv,noheader; date -u; } | tee "$out/device.txt"
echo "round,build,sampler,light,samples_per_second" > "$out/rates.csv"
for r in $(seq "$rounds"); do
  for b in $builds; do
    for v in $variants; do
      timeout 30 .gpu-var/run.sh "$b" render scenes/sampleScene.txt --res 800x800 --spp 1024 \
        --sampler "${v%/*}" --light-sampling "${v#*/}" -q -o /tmp/r.exr --stats /tmp/r.json \
        && python3 -c "import json;print('$r,$b,${v%/*},${v#*/},%.4g' % json.load(open('/tmp/r.json'))['samples_per_second'])" \
        | tee -a "$out/rates.csv"
    done
  done
done
tte=${TTE_BUILD:-final}
args=()
for v in ${TTE_VARIANTS:-independent/mixed independent/solid-angle sobol/mixed sobol/solid-angle}; do args+=(--variant "$v"); done
timeout "${TTE_SECONDS:-200}" python3 -m aperture_tools.experiments.time_to_error scenes/sampleScene.txt \
  --reference /tmp/ref.exr --reference-spp 65536 --res 800x800 --spp 256,1024,4096 --target 1e-3 \
  --repeat "${TTE_REPEAT:-2}" "${args[@]}" --aperture ".gpu-var/run.sh $tte" \
  --json "$out/tte.json" --work /tmp/tte 2>&1 | tail -12 | tee "$out/tte.txt"
if [[ ${LIGHT_SAMPLING_TABLE:-1} == 1 ]]; then
  timeout 100 bench/light_sampling_efficiency.sh render ".gpu-var/run.sh $tte" /tmp/lse 512x512 1024 2 \
    && bench/light_sampling_efficiency.sh pairs /tmp/lse ".gpu-var/run.sh $tte" | tee "$out/light_sampling.md"
fi
: > "$out/tests.txt"
read -r -a filters <<< "${FILTERS:-}"
i=0
for t in ${TESTS:-}; do
  echo "## $t ${filters[$i]:-*}" >> "$out/tests.txt"
  timeout 120 .gpu-var/run.sh "$t" --gtest_brief=1 --gtest_filter="${filters[$i]:-*}" 2>&1 | tail -15 >> "$out/tests.txt"
  i=$((i + 1))
done
tail -40 "$out/tests.txt"
