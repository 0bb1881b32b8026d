#!/usr/bin/env bash
# One device call (repository root; carry .gpu-var packed by ../shared/gpu/pack.sh with the
# aperture builds to compare, stripped and gzipped into .gpu-var/bin, one file per build, named
# after it): samples per second of each build on the sample scene (800x800, 1024 spp, the
# defaults' kernel) for independent/sobol x area/solid-angle, ROUNDS interleaved rounds; then
# time to relMSE 1e-3 with the build named by TTE_BUILD for the variants in TTE_VARIANTS.
# Writes $OUT/rates.csv, tte.json, tte.txt, device.txt.
set -uo pipefail
out=${OUT:-out/session}
rounds=${ROUNDS:-2}
builds=${BUILDS:-base new}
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
if [[ -n ${TTE_BUILD:-} ]]; then
  args=()
  for v in ${TTE_VARIANTS:-independent/mixed sobol/mixed}; do args+=(--variant "$v"); done
  timeout "${TTE_SECONDS:-240}" python3 -m aperture_tools.experiments.time_to_error scenes/sampleScene.txt \
    --reference /tmp/ref.exr --reference-spp 65536 --res 800x800 --spp 256,1024,4096 --target 1e-3 \
    --repeat "${TTE_REPEAT:-1}" "${args[@]}" --aperture ".gpu-var/run.sh $TTE_BUILD" \
    --json "$out/tte.json" --work /tmp/tte 2>&1 | tail -20 | tee "$out/tte.txt"
fi
