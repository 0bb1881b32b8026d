#!/usr/bin/env bash
# `cmake --install --component python` into a fresh prefix: the packages and the module land in
# its site-packages, import from there (no checkout on the path) and render.
#   cmake_install_test.sh PYTHON BUILD_DIR SCENE
set -euo pipefail
python=$1 build=$2 scene=$3
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" --component python >/dev/null
site=$(find "$prefix" -type d -name site-packages | head -1)
test -n "$site" || { echo "no site-packages under $prefix" >&2; exit 1; }
cd "$prefix"
env -u APERTURE_MODULE_DIR PYTHONPATH="$site" "$python" - "$scene" "$site" <<'PY'
import sys
import aperture
scene, site = sys.argv[1], sys.argv[2]
assert aperture.__file__.startswith(site) and aperture._ext.__file__.startswith(site), aperture._ext.__file__
img = aperture.render(scene, spp=2, res=(8, 8), quiet=True)
assert img.rgb.shape == (8, 8, 3), img
print("installed under", site, img)
PY
