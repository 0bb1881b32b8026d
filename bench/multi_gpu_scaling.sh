#!/usr/bin/env bash
# Multi-GPU scaling of `aperture render --devices` on one host: samples/s on 1..N GPUs for the
# sample scene and the sample scene plus a 1M-triangle bumpy sphere, and the scaling
# efficiency E(n) = samples/s on n GPUs / (n * samples/s on 1 GPU, also through --devices).
# A plain one-device render (--device) is measured too, to show the cost of the chunking.
# Each run is time-limited (every device busy for the whole run), so it measures steady
# throughput whatever the GPU; seconds exclude set-up and pipeline compilation.
#
#   bash bench/multi_gpu_scaling.sh [--aperture CMD] [--gpus 0,1,...] [--seconds S] [--res WxH]
#                                   [--repeats R] [--out FILE.jsonl]
# Defaults: CMD = ".gpu/run.sh aperture" when packed (see README, "Running on the GPU machine"),
# else build/aperture; --gpus = every discrete or integrated GPU that
# `aperture list-devices` prints; 8 s per run; 800x800; best of 2; results appended to
# $OUT/multi_gpu.jsonl (else bench/results/multi_gpu_DATE.jsonl), one JSON line per run.
# A smoke test on lavapipe: --gpus 0,0 (two logical devices sharing the CPU: E ~ 0.5 there).
set -euo pipefail
cd "$(dirname "$0")/.."

aperture=""
gpus=""
seconds=8
res=800x800
repeats=2
out=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --aperture) aperture=$2; shift 2 ;;
    --gpus) gpus=$2; shift 2 ;;
    --seconds) seconds=$2; shift 2 ;;
    --res) res=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
if [[ -z $aperture ]]; then
  if [[ -x .gpu/run.sh ]]; then aperture=".gpu/run.sh aperture"; else aperture=build/aperture; fi
fi
if [[ -z $out ]]; then
  if [[ -n ${OUT:-} ]]; then out=$OUT/multi_gpu.jsonl; else out=bench/results/multi_gpu_$(date +%F).jsonl; fi
fi
mkdir -p "$(dirname "$out")"
command -v nvidia-smi > /dev/null && nvidia-smi --query-gpu=index,name,driver_version --format=csv,noheader

$aperture list-devices
if [[ -z $gpus ]]; then
  gpus=$($aperture list-devices | awk -F: '/\((discrete|integrated) GPU/ {printf "%s%s", sep, $1; sep=","}')
fi
[[ -n $gpus ]] || { echo "no GPU found; pass --gpus LIST (e.g. 0,0 on lavapipe)" >&2; exit 1; }
IFS=, read -r -a list <<< "$gpus"
n_max=${#list[@]}
echo "GPUs (device indices): $gpus; $seconds s per run, $res, best of $repeats"

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# A 1M-triangle bumpy latitude-longitude sphere (501 rings x 1000 segments, outward winding),
# written by awk so the GPU machine needs nothing else; placed in the sample scene as
# OBJECT 9 in front of its spheres, as bench/mesh_bench does.
awk -v R=501 -v S=1000 'BEGIN {
  pi = 3.14159265358979
  print "v 0 1.0 0"
  for (i = 1; i < R; i++) {
    t = pi * i / R
    for (j = 0; j < S; j++) {
      p = 2 * pi * j / S
      r = 1 + 0.15 * sin(7 * t) * sin(5 * p)
      printf "v %.6f %.6f %.6f\n", r * sin(t) * cos(p), r * cos(t), r * sin(t) * sin(p)
    }
  }
  print "v 0 -1.0 0"
  bottom = (R - 1) * S + 2
  for (j = 0; j < S; j++) printf "f 1 %d %d\n", 2 + (j + 1) % S, 2 + j
  for (i = 1; i < R - 1; i++) {
    for (j = 0; j < S; j++) {
      a = 2 + (i - 1) * S + j; b = 2 + (i - 1) * S + (j + 1) % S
      c = a + S; d = b + S
      printf "f %d %d %d\nf %d %d %d\n", a, b, c, b, d, c
    }
  }
  for (j = 0; j < S; j++) {
    a = 2 + (R - 2) * S + j; b = 2 + (R - 2) * S + (j + 1) % S
    printf "f %d %d %d\n", a, b, bottom
  }
}' > "$tmp/bumpy_1m.obj"
cp scenes/sampleScene.txt "$tmp/sample.txt"
{ cat scenes/sampleScene.txt
  printf '\n\nOBJECT 9\n%s\nmaterial 0\nframe 0\nTRANS 1.5 2 3\nROTAT 0 30 0\nSCALE 3 3 3\n' "$tmp/bumpy_1m.obj"
} > "$tmp/mesh_1m.txt"
echo "1M-triangle mesh: $(grep -c '^f ' "$tmp/bumpy_1m.obj") triangles, $(du -m "$tmp/bumpy_1m.obj" | cut -f1) MB OBJ"

# Best samples/s of $repeats time-limited renders; appends each run's stats line to $out.
measure() {  # scene label devices-flag...
  local scene=$1 label=$2; shift 2
  local best=0 i sps
  for ((i = 0; i < repeats; i++)); do
    $aperture render "$scene" --res "$res" --spp 1000000000 --time-limit "$seconds" --seed $((i + 1)) \
      --quiet -o "$tmp/img.exr" --stats "$tmp/s.json" "$@" > /dev/null
    { printf '{"bench": "multi_gpu_scaling", "scene_label": "%s", "args": "%s", "stats": ' "$label" "$*"
      tr -d '\n' < "$tmp/s.json" | sed 's/  */ /g'; echo '}'; } >> "$out"
    sps=$(grep -o '"samples_per_second": [0-9.e+]*' "$tmp/s.json" | head -1 | awk '{print $2}')
    best=$(awk -v a="$best" -v b="$sps" 'BEGIN {print (b > a) ? b : a}')
  done
  echo "$best"
}

for entry in "sample:$tmp/sample.txt" "mesh_1m:$tmp/mesh_1m.txt"; do
  label=${entry%%:*}
  scene=${entry#*:}
  plain=$(measure "$scene" "$label" --device "${list[0]}")
  printf '\n%s (%s): plain --device %s: %.4g samples/s\n' "$label" "$res" "${list[0]}" "$plain"
  printf '%6s %-24s %14s %9s %11s\n' GPUs devices samples/s speedup efficiency
  one=0
  for ((n = 1; n <= n_max; n++)); do
    devices=$(IFS=,; echo "${list[*]:0:n}")
    sps=$(measure "$scene" "$label" --devices "$devices")
    [[ $n -eq 1 ]] && one=$sps
    awk -v n="$n" -v d="$devices" -v s="$sps" -v o="$one" \
      'BEGIN {printf "%6d %-24s %14.4g %9.3f %11.3f\n", n, d, s, s / o, s / (n * o)}'
  done
done
echo "runs appended to $out"
