#!/usr/bin/env bash
# The sample scene at 800x800, depth 8, five runs of a fixed budget on the default device;
# prints each run's samples/s and the median. Usage: bench/sessions/lavapipe_foundation.sh [SPP]
set -euo pipefail
cd "$(dirname "$0")/../.."
spp=${1:-16}
tmp=$(mktemp -d)
rates=()
for i in 1 2 3 4 5; do
  build/aperture render scenes/sampleScene.txt --spp "$spp" --seed "$i" --quiet \
    -o "$tmp/s.exr" --stats "$tmp/s.json"
  rate=$(grep -o '"samples_per_second": [0-9.e+]*' "$tmp/s.json" | awk '{print $2}')
  device=$(grep -o '"device": "[^"]*"' "$tmp/s.json" | cut -d'"' -f4)
  echo "run $i: $rate samples/s"
  rates+=("$rate")
done
printf '%s\n' "${rates[@]}" | sort -g | awk -v d="$device" '{a[NR]=$1} END {printf "median of %d runs: %.3g samples/s on %s\n", NR, a[int((NR+1)/2)], d}'
rm -rf "$tmp"
