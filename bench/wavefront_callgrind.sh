#!/bin/sh
# Instructions per sample of the wavefront variants and the megakernel on lavapipe, by the
# method of bench/NOTES.md: callgrind with LP_NUM_THREADS=0 (lavapipe runs on the calling
# thread), two spp values, the difference divided by the extra samples (set-up and LLVM
# compilation cancel). Usage: bench/wavefront_callgrind.sh [BUILD_DIR] [RES] [SPP_LO] [SPP_HI]
# SCENE=FILE picks the scene (default the sample), ONLY=REGEX the variants by name (grep -E).
# megakernel_default and the wavefront rows run the default build (baked where the scene allows).
set -eu
build=${1:-build-conv}
res=${2:-64}
lo=${3:-4}
hi=${4:-12}
bin="$build/aperture"
scene=${SCENE:-scenes/sampleScene.txt}
out=$(mktemp -d)
count() {  # spp, name, extra arguments...
    spp=$1; name=$2; shift 2
    LP_NUM_THREADS=0 valgrind --tool=callgrind --callgrind-out-file="$out/$name.$spp" \
        "$bin" render "$scene" --res "${res}x${res}" --spp "$spp" -o "$out/$name.$spp.exr" --quiet "$@" \
        2>"$out/$name.$spp.log"
    grep -E '^summary:|^totals:' "$out/$name.$spp" | head -1 | awk '{print $2}'
}
samples=$(( res * res * (hi - lo) ))
for variant in "megakernel_default:--kernel auto" "megakernel:--kernel specialized" "megakernel_generic:--kernel generic" \
               "wavefront_none:--integrator-impl wavefront --compaction none" \
               "wavefront_atomic:--integrator-impl wavefront --compaction atomic" \
               "wavefront_subgroup:--integrator-impl wavefront --compaction subgroup" \
               "wavefront_scan:--integrator-impl wavefront --compaction scan" \
               "wavefront_atomic_bin:--integrator-impl wavefront --compaction atomic --material-sort bin" \
               "wavefront_subgroup_bin:--integrator-impl wavefront --compaction subgroup --material-sort bin" \
               "wavefront_scan_bin:--integrator-impl wavefront --compaction scan --material-sort bin"; do
    name=${variant%%:*}
    args=${variant#*:}
    if [ -n "${ONLY:-}" ] && ! echo "$name" | grep -Eq "$ONLY"; then continue; fi
    # Warm Mesa's shader cache first, so neither counted run compiles a pipeline. Under
    # valgrind (--tool=none is quick): apparently llvmpipe's cache key holds the CPU features, and
    # valgrind's emulated CPU has other ones, so a warm-up outside it does not count (seen:
    # 3.9 G instead of 0.42 G instructions for the first counted run of a new variant).
    LP_NUM_THREADS=0 valgrind --tool=none "$bin" render "$scene" --res "${res}x${res}" --spp 1 \
        -o "$out/warm.exr" --quiet $args 2>/dev/null
    a=$(count "$lo" "$name" $args)
    b=$(count "$hi" "$name" $args)
    echo "$name $a $b $(( (b - a) / samples ))"
done
rm -rf "$out"
