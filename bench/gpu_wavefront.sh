#!/usr/bin/env bash
# The wavefront against the megakernel on the GPU machine, in one call, over packed builds:
# the CLI's --stats for every variant on every benchmark scene (800x800, 256 spp, depth 8,
# two interleaved rounds, the base build's binary beside the new one where .gpu-base has it),
# the benchmark rows against those renders (bench/check_agreement.py), the benchmark's rows
# (aperture_wavefront_bench: defaults, spp sweep, pool sizes, compactions, material sort) and
# the wavefront's equality tests on the real GPU. Pack first, here:
#   bench/pack_gpu.sh build                    # .gpu: the new build
#   ../shared/gpu/pack.sh .gpu-base BASE_BUILD/tracer/cli/aperture; echo COMMIT > .gpu-base/COMMIT
# then carry .gpu and .gpu-base and run `bash bench/gpu_wavefront.sh` (SECTIONS, VARIANTS and
# BENCH_FILTER pick parts). Results in $OUT:
#   cli.jsonl        one --stats line per render, with "binary", "variant" and "round" added
#   agreement.txt    benchmark rows against `aperture render --stats` (10% tolerance)
#   wavefront.json   Google Benchmark JSON of the rows
#   tests.txt        wavefront_tests (statistical equality with the megakernel)
#   log.txt          everything printed
set -uo pipefail
out=${OUT:-out/gpu}
mkdir -p "$out"
exec > >(tee "$out/log.txt") 2>&1
here=$(pwd)
# The benchmark's labels name scene files under the build's source folder, /work/main.
[[ -e /work/main ]] || { mkdir -p /work && ln -s "$here" /work/main; }
for f in .gpu/bin/*.gz .gpu-base/bin/*.gz; do [[ -e $f ]] && gunzip -f "$f"; done
chmod +x .gpu/bin/* 2>/dev/null
binaries="aperture"
if [[ -e .gpu-base/bin/aperture ]]; then
  chmod +x .gpu-base/bin/aperture; cp .gpu-base/bin/aperture .gpu/bin/aperture_base
  binaries="aperture_base aperture"
fi
echo "base $(cat .gpu-base/COMMIT 2>/dev/null || echo none) new $(cat .gpu/COMMIT 2>/dev/null)"
run=.gpu/run.sh
tmp=$(mktemp -d)
export APERTURE_CACHE_DIR=$tmp/cache
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader
date -u
sections=${SECTIONS:-cli agreement bench tests}
on() { [[ " $sections " == *" $1 "* ]]; }
stamp() { echo "-- $(date -u +%T) $*"; }

# The mesh scenes the benchmark writes (the sample with a 100k-triangle OBJ).
timeout 120 $run aperture_wavefront_bench --benchmark_filter='BM_MegakernelRef/defaults/mesh100k/' \
  --benchmark_min_time=0.01 >/dev/null 2>&1
mesh100k=$(ls /tmp/aperture-bench-meshes/mesh100k.txt 2>/dev/null)
scenes="scenes/sampleScene.txt scenes/materials.txt scenes/meshes/meshScene.txt $mesh100k bench/scenes/heavy_shading.txt"

if on cli; then
  stamp "cli"
  wf="--integrator-impl wavefront --compaction"
  variants=("megakernel:" "wavefront:--integrator-impl wavefront" "none:$wf none"
            "atomic:$wf atomic" "subgroup:$wf subgroup" "scan:$wf scan"
            "subgroup_sort:$wf subgroup --material-sort bin" "scan_sort:$wf scan --material-sort bin")
  # VARIANTS="megakernel wavefront scan_sort" picks some by name.
  if [[ -n ${VARIANTS:-} ]]; then
    picked=()
    for v in "${variants[@]}"; do [[ " $VARIANTS " == *" ${v%%:*} "* ]] && picked+=("$v"); done
    variants=("${picked[@]}")
  fi
  for round in 1 2; do
    for scene in $scenes; do
      for bin in $binaries; do
        for v in "${variants[@]}"; do
          name=${v%%:*}; flags=${v#*:}
          # The base build once, with the variants that the comparison needs.
          [[ $bin == aperture_base && ( $round == 2 || $name == *_sort || $name == atomic || $name == wavefront ) ]] && continue
          # The base build has the variants the new one has, but the new flags.
          timeout 60 $run $bin render $scene --res 800x800 --spp 256 --max-depth 8 --seed $round \
            $flags --quiet -o "$tmp/r.exr" --stats "$tmp/r.json" >/dev/null 2>"$tmp/err" ||
            { echo "failed: $bin $scene $name: $(tail -1 "$tmp/err")"; continue; }
          python3 -c "import json,sys; d=json.load(open(sys.argv[1])); d.update(binary=sys.argv[2], variant=sys.argv[3], round=int(sys.argv[4])); print(json.dumps(d))" \
            "$tmp/r.json" $bin $name $round >> "$out/cli.jsonl"
        done
      done
    done
  done
  python3 - "$out/cli.jsonl" <<'PY'
import json, sys, collections
rows = collections.defaultdict(list)
for line in open(sys.argv[1]):
    d = json.loads(line)
    rows[(d["scene"], d["binary"], d["variant"])].append(d["samples_per_second"])
for (scene, binary, variant), v in sorted(rows.items()):
    print(f"{scene:45s} {binary:14s} {variant:14s} " + " ".join(f"{x / 1e9:.3f}" for x in v) + " G/s")
PY
fi

if on agreement; then
  stamp "agreement"
  timeout 240 python3 bench/check_agreement.py --bench '.gpu/run.sh aperture_wavefront_bench' --aperture '.gpu/run.sh aperture' \
    --filter 'BM_(MegakernelRef|Wavefront)/defaults/(sample_closed|materials)/manual_time|BM_Wavefront/(none|scan)/sample_closed/depth:8/manual_time' \
    --rounds 3 --json "$out/agreement.json" 2>&1 | tee "$out/agreement.txt"
fi

if on bench; then
  stamp "bench"
  timeout 240 $run aperture_wavefront_bench \
    --benchmark_filter="${BENCH_FILTER:-/defaults/|/slots:|/depth:8/}" --benchmark_min_time=0.01 \
    --benchmark_out="$out/wavefront.json" --benchmark_out_format=json 2>&1 | grep -E "^BM_" | cut -c1-160
fi

if on tests; then
  stamp "tests"
  timeout 180 $run wavefront_tests --gtest_brief=1 > "$out/tests.txt" 2>&1
  grep -E "PASSED|FAILED" "$out/tests.txt"
fi
stamp "done"
