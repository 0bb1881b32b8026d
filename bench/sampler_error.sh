#!/bin/bash
# Error per sample of each --sampler x --light-sampling on the sample scene (issue 19): relMSE
# against an independent/area render of REF_SPP samples (another estimator, another seed), at
# SPPS samples per pixel. Usage: bench/sampler_error.sh OUT_DIR [RES] [REF_SPP] [SPPS...]
# needs build/tracer/cli/aperture and build/validation/aperture-compare; prints a table.
# A reference already at OUT_DIR/ref.exr is used as it is (e.g. one rendered on the H100: the
# lavapipe time to an error at 800x800 needs one of 65536 spp). ONLY="sampler:light ..." limits
# the combinations. The last column is the seconds to relMSE TARGET (default 1e-3) extrapolated
# from this row with the slope -1 of an unbiased Monte Carlo estimator: seconds * relMSE / TARGET.
set -euo pipefail
out=${1:?usage: bench/sampler_error.sh OUT_DIR [RES] [REF_SPP] [SPPS...]}
res=${2:-100}
ref_spp=${3:-8192}
shift $(( $# < 3 ? $# : 3 ))
spps=("${@:-16 64 256 1024}")
read -r -a spps <<< "${spps[*]}"
root=$(cd "$(dirname "$0")/.." && pwd)
aperture=${APERTURE:-$root/build/tracer/cli/aperture}
compare=${COMPARE:-$root/build/validation/aperture-compare}
scene=$root/scenes/sampleScene.txt
mkdir -p "$out"
common=(--res "${res}x${res}" --frame 0 --quiet)
if [ ! -f "$out/ref.exr" ]; then
    "$aperture" render "$scene" "${common[@]}" --spp "$ref_spp" --seed 1000 -o "$out/ref.exr" --stats "$out/ref.json"
fi
target=${TARGET:-1e-3}
only=${ONLY:-}
printf "sampler light spp relMSE relMSE*spp samples_per_second seconds seconds_to_%s\n" "$target"
for sampler in independent stratified sobol; do
    for light in area solid-angle; do
        if [ -n "$only" ] && [[ " $only " != *" $sampler:$light "* ]]; then continue; fi
        for spp in "${spps[@]}"; do
            name="${sampler}_${light}_${spp}"
            [ -f "$out/$name.exr" ] || "$aperture" render "$scene" "${common[@]}" --spp "$spp" --seed 1 \
                --sampler "$sampler" --light-sampling "$light" -o "$out/$name.exr" --stats "$out/$name.json"
            rel=$( ("$compare" "$out/$name.exr" "$out/ref.exr" --out-dir "$out/compare" || true) | awk '/^relMSE/ {print $2}')
            rate=$(grep -o '"samples_per_second": [0-9.e+-]*' "$out/$name.json" | awk '{print $2}')
            secs=$(grep -o '"seconds": [0-9.e+-]*' "$out/$name.json" | head -1 | awk '{print $2}')
            printf "%s %s %s %s %s %s %s %s\n" "$sampler" "$light" "$spp" "$rel" \
                "$(awk -v r="$rel" -v s="$spp" 'BEGIN {printf "%.4g", r * s}')" "$rate" "$secs" \
                "$(awk -v r="$rel" -v s="$secs" -v t="$target" 'BEGIN {printf "%.4g", s * r / t}')"
        done
    done
done
