#!/usr/bin/env bash
# Mesh scale benchmark: procedural bumpy spheres of about 1k, 10k, 100k and 1M triangles in
# the sample scene; prints load/build seconds, GPU memory and rays/s relative to the sample
# scene, and appends JSON lines to bench/results/mesh_<date>.jsonl.
#   bash bench/mesh_bench.sh [BUILD_DIR] [RES] [SPP]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
res="${2:-200}"
spp="${3:-8}"
mkdir -p bench/results
"$build/bench/aperture_mesh_bench" --sizes 1000,10000,100000,1000000 --res "$res" --spp "$spp" \
  --out "bench/results/mesh_$(date +%F).jsonl"
