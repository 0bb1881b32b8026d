#!/usr/bin/env bash
# GPU references: every scene with a stored Mitsuba 3 reference, rendered by Aperture on the
# GPU at about a million samples per pixel, and the check of fresh GPU renders against them.
#
#   validation/gpu_references.sh --pack [BUILD]    here: pack .gpu (gpu_validation.sh --pack,
#                                                  which also packs aperture-gpu-reference)
#   bash validation/gpu_references.sh make         there (carry .gpu): write
#                                                  validation/references/gpu/NAME.exr and
#                                                  gpu/manifest.txt, logs under $OUT
#   bash validation/gpu_references.sh check        there: each scene again at 1/16 of its
#                                                  reference's spp, another seed, compared
#                                                  with its GPU reference; $OUT/gpu_reference_check.txt
#   options: --local BUILD (this machine's default device and BUILD's binaries), --spp N
#   (make: most spp per pixel, 1048576), --replicas R (make: 8), --budget S (make: seconds of
#   render time for all scenes together, 240), --divisor D (check: 16), --only a,b (names)
#
# The scenes: each line of validation/references/manifest.txt, the stress scenes with a stored
# reference (stress_NAME.exr: scenes/stress/NAME.txt, 24x24, depth 8, as stress_test.cpp) and
# the pr13 medium (pr13_sss.exr: 16x16, depth 16, as medium_test.cpp). A scene renders at K
# times its resolution (K the power of 2 that makes it at least 512 wide) and
# aperture-gpu-reference averages K x K blocks (its header says why that is the same
# estimator), as R replicas of independent seeds (1000 + r) whose spread is the stored
# variance. A pilot render per scene measures the rate; the spp is the largest power of 2 up to
# --spp that fits the scene's share of --budget. The check renders one more seed (5000) and
# compares with the per-pixel Welch test and the image-mean z-test (alpha 0.01, 99.75%, |z| < 4),
# then the same render scaled by 0.998, 1.002 and 1.005, and prints the relative image-mean
# difference the test resolves (4 sigma). Exit status of check: 0 when every scene passes.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd) || exit 2

mode="" build="" max_spp=1048576 replicas=8 budget=240 divisor=16 only=""
while (($#)); do
  case $1 in
    --pack) mode=pack; [[ ${2:-} && $2 != --* ]] && { build=$(cd "$2" && pwd) || exit 2; shift; } ;;
    make|check) mode=$1 ;;
    --local) build=$(cd "$2" && pwd) || exit 2; shift ;;
    --spp) max_spp=$2; shift ;;
    --replicas) replicas=$2; shift ;;
    --budget) budget=$2; shift ;;
    --divisor) divisor=$2; shift ;;
    --only) only=$2; shift ;;
    -h|--help) sed -n '2,30p' "$0"; exit 0 ;;
    *) echo "gpu_references.sh: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
[[ -n $mode ]] || { echo "gpu_references.sh: say --pack, make or check (--help)" >&2; exit 2; }
# Scenes, references and .gpu are found from the repository root (BUILD was resolved above).
cd "$root" || exit 2
if [[ $mode == pack ]]; then
  # .gpu lands in the repository root, where the run's carry names it.
  exec bash validation/gpu_validation.sh --pack "${build:-build}"
fi

refs=validation/references
out=${OUT:-out/gpu_references}
mkdir -p "$out" "$refs/gpu"
if [[ -n $build ]]; then
  ap=$build/aperture tool=$build/validation/references/aperture-gpu-reference
  device="default Vulkan device ($(vulkaninfo --summary 2>/dev/null | grep -m1 deviceName | sed 's/.*= //'))"
else
  [[ -x .gpu/run.sh ]] || { echo "no .gpu/run.sh: pack first (--pack BUILD) and carry .gpu" >&2; exit 2; }
  for f in .gpu/bin/*.gz; do [[ -e $f ]] && gunzip -f "$f"; done
  chmod +x .gpu/bin/*
  ap=".gpu/run.sh aperture" tool=".gpu/run.sh aperture-gpu-reference"
  device=$(nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null | head -1)
fi
# A render that outruns this (a rate misjudged by the pilot) fails its scene, not the run.
ap="timeout ${APERTURE_RENDER_TIMEOUT:-120} $ap"
export APERTURE_CACHE_DIR=${APERTURE_CACHE_DIR:-$(mktemp -d)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
today=$(date -u +%Y-%m-%d)

# name|scene|res|depth for every scene with a stored Mitsuba reference.
scenes() {
  while IFS='|' read -r name scene res depth _; do
    name=$(echo $name)
    [[ -z $name || $name == \#* ]] && continue
    echo "$name|$(echo $scene)|$(echo $res)|$(echo $depth)"
  done < "$refs/manifest.txt"
  for f in "$refs"/stress_*.exr; do
    n=$(basename "$f" .exr)
    echo "$n|scenes/stress/${n#stress_}.txt|24x24|8"
  done
  [[ -e $refs/pr13_sss.exr ]] && echo "pr13_sss|scenes/upstream/pr13-sampleSceneSSS.txt|16x16|16"
}
wanted() { [[ -z $only || ",$only," == *",$1,"* ]]; }
# The power of 2 that makes WIDTH at least 512 pixels.
factor() { local k=1; while ((k * $1 < 512)); do k=$((k * 2)); done; echo $k; }
# A field of the stats JSON (numbers only).
stat() { sed -nE "s/.*\"$2\": *([0-9.eE+-]+).*/\1/p" "$1" | head -1; }

if [[ $mode == make ]]; then
  list=$(scenes | while IFS='|' read -r n _; do wanted "$n" && echo x; done | wc -l)
  share=$(awk -v b="$budget" -v n="$list" 'BEGIN { printf "%.3f", b / (2 * n) }')
  manifest=$refs/gpu/manifest.txt
  # --only rewrites the named lines and keeps the others.
  keep=$work/keep
  grep -vE '^#' "$manifest" 2>/dev/null | while IFS= read -r line; do
    n=$(echo ${line%%|*}); wanted "$n" || echo "$line"; done > "$keep"
  log=$out/gpu_references_make.txt
  echo "# gpu_references.sh make on ${device:-unknown}, $(date -u '+%Y-%m-%d %H:%M:%S UTC'); render share ${share} s per scene" > "$log"
  failed=0 new=$work/new
  : > "$new"
  while IFS='|' read -r name scene res depth; do
    wanted "$name" || continue
    w=${res%x*} h=${res#*x} k=$(factor "${res%x*}")
    big=$((w * k))x$((h * k))
    start=$(date +%s.%N)
    # Pilot: the rate at this size, from the stats file's render seconds.
    if ! $ap render "$scene" --res "$big" --spp 64 --max-depth "$depth" --seed 999 -o "$work/pilot.exr" \
        --stats "$work/pilot.json" --quiet > "$work/$name.log" 2>&1; then
      echo "$name | pilot render failed: $(tail -1 "$work/$name.log")" | tee -a "$log"; failed=1; continue
    fi
    rate=$(stat "$work/pilot.json" samples_per_second)
    spp=$(awk -v r="$rate" -v s="$share" -v px="$((w * h))" -v m="$max_spp" -v q="$((replicas * k * k))" \
      'BEGIN { t = r * s / px; p = q; while (p * 2 <= t && p * 2 <= m) p *= 2; print p }')
    sub=$((spp / (replicas * k * k)))
    ok=1 seeds=""
    for ((r = 0; r < replicas; r++)); do
      seeds+="${seeds:+,}$((1000 + r))"
      $ap render "$scene" --res "$big" --spp "$sub" --max-depth "$depth" --seed $((1000 + r)) \
        -o "$work/$name.$r.exr" --stats "$work/$name.$r.json" --quiet >> "$work/$name.log" 2>&1 || ok=0
    done
    seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
    # The replicas' render time (stats 'seconds': the batches, no start-up or file writing).
    rendered=$(for j in "$work/$name".[0-9]*.json; do stat "$j" seconds; done |
      awk '{ s += $1 } END { printf "%.2f", s }')
    cmd="aperture render $scene --res $big --spp $sub --max-depth $depth --seed S -o S.exr, S = $seeds; aperture-gpu-reference stack --block $k"
    if ((ok)) && $tool stack --block "$k" --out "$refs/gpu/$name.exr" --meta "reference:device=$device" \
        --meta "reference:date=$today" --meta "reference:command=$cmd" "$work/$name".[0-9]*.exr \
        > "$work/$name.stack" 2>&1; then
      echo "$name | $scene | $res | $depth | $spp | $replicas | $big, $sub spp each | $device | $today | $seconds | $cmd" >> "$new"
      echo "$name | $res x$k | pilot $(printf '%.3g' "$rate") samples/s | $spp spp = $replicas x $sub x $k^2 | ${seconds} s (rendering ${rendered} s) | $(sed 's/.*; //' "$work/$name.stack")" | tee -a "$log"
    else
      echo "$name | FAILED: $(tail -2 "$work/$name.log" "$work/$name.stack" 2>/dev/null | tr '\n' ' ')" | tee -a "$log"; failed=1
    fi
  done < <(scenes)
  {
    echo "# GPU references (validation/references/README.md, \"GPU references\"). Written by validation/gpu_references.sh make."
    echo "# name | scene | resolution | max depth | spp per pixel | replicas | each replica: render size, spp | device, driver | date | seconds | command"
    cat "$keep" "$new"
  } > "$manifest"
  echo "# finished $(date -u '+%Y-%m-%d %H:%M:%S UTC'): $([[ $failed -eq 0 ]] && echo "every scene made" || echo FAILURES)" | tee -a "$log"
  exit $failed
fi

# check
summary=$out/gpu_reference_check.txt
{
  echo "# gpu_references.sh check on ${device:-unknown}, $(date -u '+%Y-%m-%d %H:%M:%S UTC'): a fresh render at 1/$divisor of each GPU reference's spp (seed 5000) against it"
  echo "# name | per-pixel pass | image-mean z (R, G, B) | relative mean difference resolved (4 sigma, worst channel) | result | the render scaled by 0.998, 1.002, 1.005"
} > "$summary"
passed=0 total=0
while IFS='|' read -r name scene res depth spp _replicas each _; do
  name=$(echo $name) scene=$(echo $scene) res=$(echo $res) depth=$(echo $depth) spp=$(echo $spp)
  [[ -z $name || $name == \#* ]] && continue
  wanted "$name" || continue
  total=$((total + 1))
  big=$(echo "${each%%,*}" | tr -d ' ') w=${res%x*}
  k=$(( ${big%x*} / w ))
  sub=$((spp / divisor / (k * k)))
  if ((sub < 1)) || ! $ap render "$scene" --res "$big" --spp "$sub" --max-depth "$depth" --seed 5000 \
      -o "$work/$name.exr" --quiet > "$work/$name.log" 2>&1 ||
     ! $tool block --block "$k" --out "$work/$name.fresh.exr" "$work/$name.exr" >> "$work/$name.log" 2>&1; then
    echo "$name | render failed: $(tail -1 "$work/$name.log") | | | FAIL" >> "$summary"; continue
  fi
  line=$($tool compare "$work/$name.fresh.exr" "$refs/gpu/$name.exr" --scales 0.998,1.002,1.005 --label "$name")
  [[ $? -eq 0 ]] && passed=$((passed + 1))
  echo "$line" >> "$summary"
done < "$refs/gpu/manifest.txt"
echo "# $passed of $total scenes pass against their GPU reference, $(date -u '+%Y-%m-%d %H:%M:%S UTC')" >> "$summary"
cat "$summary"
((total > 0 && passed == total))
