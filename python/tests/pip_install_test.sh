#!/usr/bin/env bash
# The pip route end to end: a venv with the system's packages (numpy from Debian), the package
# installed editable by `pip install --no-build-isolation -e` from a copy of python/ (so the
# checkout is left as it was), its module built by CMake in the given build folder, then
# imported from another folder with no PYTHONPATH and a render checked.
#   pip_install_test.sh PYTHON BUILD_DIR PYTHON_SOURCE_DIR SCENE
set -euo pipefail
python=$1 build=$2 source=$3 scene=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$python" -m venv --system-site-packages "$tmp/venv"
mkdir "$tmp/src"
cp -r "$source/aperture" "$source/aperture_tools" "$source/pyproject.toml" "$source/setup.py" "$tmp/src/"
rm -f "$tmp/src/aperture/"_aperture*.so
APERTURE_BUILD_DIR=$build "$tmp/venv/bin/pip" install -q --no-index --no-build-isolation -e "$tmp/src"
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
env -u PYTHONPATH -u APERTURE_MODULE_DIR "$tmp/venv/bin/python" - "$scene" "$tmp/src" <<'PY'
import os, sys
import aperture
scene, installed = sys.argv[1], sys.argv[2]
assert aperture.__file__.startswith(installed), aperture.__file__
assert aperture._ext.__file__.startswith(os.path.join(installed, "aperture")), aperture._ext.__file__
img = aperture.render(scene, spp=4, res=(16, 16), quiet=True)
assert img.rgb.shape == (16, 16, 3) and img.variance.shape == (16, 16, 3), img
assert img.stats["spp"] == 4 and img.rgb.max() > 0.0, img.stats
print("pip route: %s from %s, %r" % (aperture.__name__, os.path.dirname(aperture.__file__), img))
PY
