#!/usr/bin/env bash
# Error per second of the --light-sampling modes, from each render's own variance layer:
#
#   bench/light_sampling_efficiency.sh render APERTURE OUT RES SPP SEEDS   renders (any device)
#   bench/light_sampling_efficiency.sh report OUT                          the table (here)
#
# render: the sample scene (box lights), plane_sphere_light (one sphere) and plane_two_lights
# (a sphere and a box), each mode with SEEDS seeds, modes interleaved within a seed so a
# change of load falls on all alike; OUT/SCENE__MODE__SEED.exr and .json. APERTURE may be a
# command with arguments (".gpu/run.sh aperture" on the GPU machine).
# report: per scene and mode the median over seeds of the expected relMSE (the mean over pixel
# channels of the variance of the mean over mean^2 + 1e-4, the mixed render's mean as every
# mode's denominator), of the render's seconds, and of their product, the error-time product
# whose inverse is the efficiency; lower is better. Needs python3 with numpy and OpenImageIO.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
scenes=(sample_scene:scenes/sampleScene.txt plane_sphere_light:scenes/validation/plane_sphere_light.txt
        plane_two_lights:scenes/validation/plane_two_lights.txt)
modes=(area solid-angle mixed)
case ${1:-} in
  render)
    read -r -a aperture <<< "$2"; out=$3 res=$4 spp=$5 seeds=$6
    mkdir -p "$out"
    for entry in "${scenes[@]}"; do
      name=${entry%%:*} scene=$here/${entry#*:}
      for seed in $(seq 1 "$seeds"); do
        for mode in "${modes[@]}"; do
          "${aperture[@]}" render "$scene" --res "$res" --spp "$spp" --seed "$seed" \
            --light-sampling "$mode" -o "$out/${name}__${mode}__$seed.exr" \
            --stats "$out/${name}__${mode}__$seed.json" >/dev/null 2>&1
        done
      done
    done ;;
  report)
    python3 - "$2" <<'PY'
import glob, json, os, statistics, sys
import numpy as np, OpenImageIO as oiio

def load(path):
    f = oiio.ImageInput.open(path)
    spec, px = f.spec(), f.read_image(format="float")
    f.close()
    names = list(spec.channelnames)
    px = np.asarray(px).reshape(spec.height, spec.width, len(names))
    pick = lambda cs: np.stack([px[..., names.index(c)] for c in cs], -1)
    return pick("RGB"), pick(["variance.R", "variance.G", "variance.B"])

out = sys.argv[1]
runs = {}
for exr in sorted(glob.glob(os.path.join(out, "*.exr"))):
    scene, mode, seed = os.path.basename(exr)[:-4].split("__")
    runs.setdefault(scene, {}).setdefault(mode, []).append(exr)
print("| scene | mode | relMSE (expected) | seconds | relMSE x s | vs area |")
print("| --- | --- | --- | --- | --- | --- |")
for scene, modes in runs.items():
    denom = np.mean([load(p)[0] for p in modes["mixed"]], axis=0) ** 2 + 1e-4
    rows = {}
    for mode, paths in modes.items():
        rel, sec = [], []
        for p in paths:
            rel.append(float(np.mean(load(p)[1] / denom)))
            sec.append(json.load(open(p[:-4] + ".json"))["seconds"])
        rows[mode] = (statistics.median(rel), statistics.median(sec),
                      statistics.median(r * s for r, s in zip(rel, sec)))
    for mode in ("area", "solid-angle", "mixed"):
        if mode in rows:
            r, s, rs = rows[mode]
            print(f"| {scene} | {mode} | {r:.3g} | {s:.3g} | {rs:.3g} | {rows['area'][2] / rs:.3g}x |")
PY
    ;;
  *) sed -n '2,15p' "$0"; exit 2 ;;
esac
