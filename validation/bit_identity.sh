#!/usr/bin/env bash
# Before/after check of a refactoring that must not change a bit: renders a fixed set of
# megakernel variants (every --kernel x --geometry on the sample scene, regeneration, the direct
# integrator, DOF, meshes, a scattering medium, motion blur, scenes/materials.txt, nested glass)
# at 64x64, 4 spp, --seed 7 with two binaries and compares the EXRs' pixel bytes (not their
# headers, which carry the render time). Run it with the binary built before the change:
#   cp build/aperture /tmp/aperture_before    # before the change
#   validation/bit_identity.sh /tmp/aperture_before build/aperture
# EXTRA="--integrator-impl wavefront" renders the second binary's images with the wavefront
# (on lavapipe it gives the megakernel's bits; variants its CLI refuses count as missing).
# Exits 1 when any image differs or is missing.
set -uo pipefail
[[ $# -eq 2 ]] || { echo "usage: $0 BINARY_BEFORE BINARY_AFTER" >&2; exit 2; }
before=$1 after=$2
src=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export APERTURE_CACHE_DIR=$tmp/cache
s=$src/scenes
# The sample scene with sphere 5 of its scattering glass, and with a sphere and the camera moving.
python3 - "$s/sampleScene.txt" "$tmp" <<'PY'
import sys
s = open(sys.argv[1]).read()
m = s.replace("OBJECT 5\nsphere\nmaterial 4", "OBJECT 5\nsphere\nmaterial 5")
m = m.replace("SCATTER     0        \nABSCOEFF    .02 5.1 5.7", "SCATTER     1        \nABSCOEFF    .02 5.1 5.7")
assert m != s
open(sys.argv[2] + "/scatter.txt", "w").write(m)
cam = "frame 0\nEYE         0 4.5 12\nVIEW        0 0 -1\nUP          0 1 0"
sph = "frame 0\nTRANS       2 5 2\nROTAT       0 180 0\nSCALE       2.5 2.5 2.5"
assert cam in s and sph in s
mb = s.replace(cam, cam + "\nframe 1\nEYE         0.5 4.5 12\nVIEW        0 0 -1\nUP          0 1 0")
mb = mb.replace(sph, sph + "\nframe 1\nTRANS       0 6 2\nROTAT       0 180 0\nSCALE       2.5 2.5 2.5")
open(sys.argv[2] + "/motion.txt", "w").write(mb)
PY
render_all() {  # BINARY DIR FLAGS
  local bin=$1 dir=$2 extra=$3
  mkdir -p "$dir"
  r() {
    local name=$1; shift
    nice -n 19 "$bin" render "$@" --res 64x64 --spp 4 --seed 7 --quiet $extra -o "$dir/$name.exr" \
      > "$dir/$name.log" 2>&1 || echo "render failed: $name ($bin $*)"
  }
  for k in generic specialized baked; do
    for g in storage uniform shared; do r sample_${k}_${g} "$s/sampleScene.txt" --kernel $k --geometry $g; done
  done
  [[ -z $extra ]] && r sample_regen "$s/sampleScene.txt" --kernel specialized --regenerate on
  r sample_direct "$s/sampleScene.txt" --kernel specialized --integrator direct
  r sample_depth2 "$s/sampleScene.txt" --kernel baked --max-depth 2
  r dof_auto "$s/dofScene.txt"
  r dof_generic "$s/dofScene.txt" --kernel generic --geometry storage
  r mesh_specialized "$s/meshes/meshScene.txt" --kernel specialized --geometry storage
  r mesh_generic_uniform "$s/meshes/meshScene.txt" --kernel generic --geometry uniform
  r mesh_shared "$s/meshes/meshScene.txt" --kernel specialized --geometry shared
  r scatter_specialized "$tmp/scatter.txt" --kernel specialized
  r scatter_baked "$tmp/scatter.txt" --kernel baked --geometry storage
  r motion_specialized "$tmp/motion.txt" --motion-blur --kernel specialized --geometry storage
  r motion_generic_shared "$tmp/motion.txt" --motion-blur --kernel generic --geometry shared
  r materials_auto "$s/materials.txt"
  r nested_auto "$s/stress/nested_glass.txt"
}
render_all "$before" "$tmp/before" ""
render_all "$after" "$tmp/after" "${EXTRA:-}"
python3 - "$tmp/before" "$tmp/after" <<'PY'
import os, struct, sys
def pixels(path):
    # The header is skipped by hand on purpose: this runs on the GPU machine, where OpenImageIO cannot travel.
    b = open(path, 'rb').read()
    i = 8  # magic and version; then attributes name\0 type\0 size value, ended by \0
    while b[i] != 0:
        type_end = b.index(0, b.index(0, i) + 1)
        i = type_end + 5 + struct.unpack_from('<i', b, type_end + 1)[0]
    return b[struct.unpack_from('<Q', b, i + 1)[0]:]  # from the first chunk on
a, b = sys.argv[1], sys.argv[2]
names = sorted(f for f in os.listdir(a) if f.endswith('.exr'))
bad = [f for f in names if not os.path.exists(os.path.join(b, f)) or pixels(os.path.join(a, f)) != pixels(os.path.join(b, f))]
for f in names: print(('DIFF  ' if f in bad else 'same  ') + f)
print(f'{len(names) - len(bad)}/{len(names)} images with identical pixels')
sys.exit(1 if bad or not names else 0)
PY
