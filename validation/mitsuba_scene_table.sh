#!/usr/bin/env bash
# Aperture against the stored Mitsuba 3 references, one line per scene: every reference of
# validation/references/manifest.txt rendered with `aperture render` (seed 7, the listed size
# and depth) and compared by `aperture-compare` (the per-pixel Welch test at the Sidak level,
# alpha 0.01, >= 99.75% of pixel-channels, and the image-mean z-test |z| < 4), then each scene
# of scenes/validation/ that has no reference, with the reason from
# validation/references/unreferenced.txt. Last line: the pass count.
#
#   validation/mitsuba_scene_table.sh [--spp N] [--aperture CMD] [--compare CMD] [--out DIR]
#
# CMD may be several words (gpu_validation.sh passes ".gpu/run.sh aperture"). Default: the
# binaries of ./build, 1024 spp. Exit status 0 when every referenced scene passes.
set -uo pipefail
cd "$(dirname "$0")/.."

spp=1024 aperture="build/aperture" compare="build/validation/aperture-compare"
out=""
while (($#)); do
  case $1 in
    --spp) spp=$2; shift ;;
    --aperture) aperture=$2; shift ;;
    --compare) compare=$2; shift ;;
    --out) out=$2; shift ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "mitsuba_scene_table.sh: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
work=$(mktemp -d)
[[ -n $out ]] || out=$work
mkdir -p "$out"
manifest=validation/references/manifest.txt

printf '# scene | reference | res, depth | Aperture spp | per-pixel pass | image-mean z (R, G, B) | result\n'
passed=0 total=0
while IFS='|' read -r name scene res depth _; do
  name=$(echo $name) scene=$(echo $scene) res=$(echo $res) depth=$(echo $depth)
  [[ -z $name || $name == \#* ]] && continue
  total=$((total + 1))
  img=$out/$name.exr
  # Word splitting of $aperture / $compare is intended (a launcher and its argument).
  if ! $aperture render "$scene" --res "$res" --spp "$spp" --max-depth "$depth" --seed 7 \
      -o "$img" --quiet > "$work/$name.render.log" 2>&1; then
    printf '%s | %s | %s, %s | %s | render failed: %s | | FAIL\n' "$scene" "$name" "$res" "$depth" \
      "$spp" "$(tail -1 "$work/$name.render.log")"
    continue
  fi
  $compare "$img" "validation/references/$name.exr" > "$work/$name.compare.log" 2>&1
  rc=$?
  pixel=$(sed -nE 's/^per-pixel Welch test: ([0-9]+ of [0-9]+) pixel-channels pass \(([0-9.]+%).*/\2 (\1)/p' \
    "$work/$name.compare.log")
  z=$(sed -nE 's/.*, z = \((.*)\)$/\1/p' "$work/$name.compare.log")
  result=FAIL
  [[ $rc -eq 0 ]] && result=PASS && passed=$((passed + 1))
  printf '%s | %s | %s, %s | %s | %s | %s | %s\n' "$scene" "$name" "$res" "$depth" "$spp" \
    "${pixel:-?}" "${z:-?}" "$result"
done < "$manifest"

# Validation scenes without a Mitsuba reference, and why.
unreferenced=0
for scene in scenes/validation/*.txt; do
  grep -qE "^[^|]*\| *$scene *\|" "$manifest" && continue
  why=$(awk -F'|' -v s="$scene" '$1 ~ "^ *" s " *$" {sub(/^ */, "", $2); print $2}' \
    validation/references/unreferenced.txt 2>/dev/null)
  printf '%s | none | | | | | not compared: %s\n' "$scene" "${why:-NO REASON GIVEN}"
  unreferenced=$((unreferenced + 1))
  [[ -n $why ]] || total=$((total + 1))
done
echo "# $passed of $total scenes pass against their Mitsuba 3 reference; $unreferenced validation scene(s) without one (reasons above)"
rm -rf "$work"
[[ $passed -eq $total ]]
