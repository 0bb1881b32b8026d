#!/bin/bash
# Error per sample of each --sampler x --light-sampling on the sample scene (issue 19): relMSE
# against an independent/area render of REF_SPP samples (another estimator, another seed), at
# SPPS samples per pixel. Usage: bench/sampler_error.sh OUT_DIR [RES] [REF_SPP] [SPPS...]
# needs build/aperture and build/validation/aperture-compare; prints a table.
# A reference already at OUT_DIR/ref.exr is used as it is (e.g. one rendered on the H100: the
# lavapipe time to an error at 800x800 needs one of 65536 spp). ONLY="sampler:light ..." limits
# the combinations. The last column is the seconds to relMSE TARGET (default 1e-3) extrapolated
# from this row with the slope -1 of an unbiased Monte Carlo estimator: seconds * relMSE / TARGET.
# STORED_REFERENCE=NAME measures against a stored independent reference instead
# (validation/references/NAME.exr, Mitsuba 3): its manifest line gives the scene, resolution
# and depth; RES must then be '-' or that width and REF_SPP '-' (nothing is rendered for it),
# and the table's last column is the relMSE the reference's own noise adds (its variance layer).
# SCENE=FILE measures another scene than the sample scene (its reference rendered as above), e.g.
# bench/scenes/plane_ellipsoid_light.txt for an ellipsoid light's cone.
set -euo pipefail
out=${1:?usage: bench/sampler_error.sh OUT_DIR [RES] [REF_SPP] [SPPS...]}
res=${2:-${STORED_REFERENCE:+-}}
res=${res:-100}
ref_spp=${3:-${STORED_REFERENCE:+-}}
ref_spp=${ref_spp:-8192}
shift $(( $# < 3 ? $# : 3 ))
spps=("${@:-16 64 256 1024}")
read -r -a spps <<< "${spps[*]}"
root=$(cd "$(dirname "$0")/.." && pwd)
aperture=${APERTURE:-$root/build/aperture}
compare=${COMPARE:-$root/build/validation/aperture-compare}
scene=${SCENE:-$root/scenes/sampleScene.txt}
if [ -n "${SCENE:-}" ] && [ -n "${STORED_REFERENCE:-}" ]; then
    echo "sampler_error.sh: SCENE and STORED_REFERENCE exclude each other (the manifest names the scene)" >&2
    exit 2
fi
mkdir -p "$out"
ref=$out/ref.exr
floor=""
if [ -n "${STORED_REFERENCE:-}" ]; then
    manifest=$root/validation/references/manifest.txt
    line=$(awk -F'|' -v n="$STORED_REFERENCE" '!/^#/ { name = $1; gsub(/ /, "", name); if (name == n) print }' "$manifest")
    [ -n "$line" ] || { echo "sampler_error.sh: STORED_REFERENCE=$STORED_REFERENCE is not in $manifest" >&2; exit 2; }
    field() { echo "$line" | awk -F'|' -v i="$1" '{ v = $i; gsub(/ /, "", v); print v }'; }
    scene=$root/$(field 2)
    stored_res=$(field 3)
    if [ "$res" != "-" ] && [ "${res}x${res}" != "$stored_res" ]; then
        echo "sampler_error.sh: RES $res is not the resolution of stored reference $STORED_REFERENCE ($stored_res, $manifest)" >&2
        exit 2
    fi
    [ "$ref_spp" = "-" ] || { echo "sampler_error.sh: REF_SPP must be '-' with STORED_REFERENCE (nothing is rendered)" >&2; exit 2; }
    ref=$root/validation/references/$STORED_REFERENCE.exr
    common=(--res "$stored_res" --max-depth "$(field 4)" --frame 0 --quiet)
else
    common=(--res "${res}x${res}" --frame 0 --quiet)
    if [ ! -f "$ref" ]; then
        "$aperture" render "$scene" "${common[@]}" --spp "$ref_spp" --seed 1000 -o "$ref" --stats "$out/ref.json"
    fi
fi
target=${TARGET:-1e-3}
only=${ONLY:-}
printf "sampler light spp relMSE relMSE*spp samples_per_second seconds seconds_to_%s%s\n" "$target" "${STORED_REFERENCE:+ reference_noise_relMSE}"
for sampler in independent stratified sobol; do
    for light in area solid-angle; do
        if [ -n "$only" ] && [[ " $only " != *" $sampler:$light "* ]]; then continue; fi
        for spp in "${spps[@]}"; do
            name="${sampler}_${light}_${spp}"
            [ -f "$out/$name.exr" ] || "$aperture" render "$scene" "${common[@]}" --spp "$spp" --seed 1 \
                --sampler "$sampler" --light-sampling "$light" -o "$out/$name.exr" --stats "$out/$name.json"
            rel=$( ("$compare" "$out/$name.exr" "$ref" --out-dir "$out/compare" || true) | awk '/^relMSE/ {print $2}')
            rate=$(grep -o '"samples_per_second": [0-9.e+-]*' "$out/$name.json" | awk '{print $2}')
            secs=$(grep -o '"seconds": [0-9.e+-]*' "$out/$name.json" | head -1 | awk '{print $2}')
            if [ -n "${STORED_REFERENCE:-}" ] && [ -z "$floor" ]; then
                # The same for every row: mean variance / (r^2 + 0.01) of the stored EXR.
                floor=$( (PYTHONPATH=$root/python /usr/bin/python3 -m aperture_tools.experiments compare \
                    "$out/$name.exr" "$ref" || true) | awk -F': ' '/"reference_rel_mse"/ {gsub(/,/, "", $2); print $2}')
            fi
            printf "%s %s %s %s %s %s %s %s%s\n" "$sampler" "$light" "$spp" "$rel" \
                "$(awk -v r="$rel" -v s="$spp" 'BEGIN {printf "%.4g", r * s}')" "$rate" "$secs" \
                "$(awk -v r="$rel" -v s="$secs" -v t="$target" 'BEGIN {printf "%.4g", s * r / t}')" "${floor:+ $floor}"
        done
    done
done
