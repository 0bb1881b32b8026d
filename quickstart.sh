#!/usr/bin/env bash
# Aperture's front door on Debian 12.
#   ./quickstart.sh build    install missing Debian packages, configure and build Release into build/
#   ./quickstart.sh render   build, then render scenes/sampleScene.txt on the default device into out/
#   ./quickstart.sh test     build, then run the whole test suite through CTest, then build the
#                            libFuzzer targets with clang (build-fuzz/) and run each briefly
#   ./quickstart.sh fuzz     only the fuzz part of `test` (APERTURE_FUZZ_SECONDS per target)
# Environment: APERTURE_JOBS (build parallelism), APERTURE_RENDER_SECONDS (render budget, default 60),
# APERTURE_FUZZ_SECONDS (seconds each fuzz target runs under `test`, default 30).
set -euo pipefail
cd "$(dirname "$0")"

packages=(
  build-essential cmake ninja-build pkg-config clang-format
  libvulkan-dev libvulkan-volk-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools libglm-dev libopenexr-dev libpng-dev libgtest-dev libbenchmark-dev
  nlohmann-json3-dev libtinygltf-dev
  python3 python3-numpy python3-pytest povray
  libglfw3-dev xvfb xdotool x11-apps imagemagick
  python3-matplotlib python3-openimageio python3-scipy python3-websocket chromium
  slurm-wlm munge
  clang libclang-rt-14-dev
  mkdocs mkdocstrings mkdocstrings-python-handlers
  pybind11-dev python3-dev python3-pip python3-venv python3-setuptools python3-wheel
  jupyter-nbconvert python3-ipykernel python3-nbformat
)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return 0
  echo "quickstart: installing ${missing[*]}"
  local sudo=""
  ((EUID == 0)) || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

build() {
  install_missing
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build --parallel "${APERTURE_JOBS:-$(nproc)}"
}

# The fuzz targets (fuzz/README.md): clang, instrumented copies of the parser, OBJ loader and
# converters only, so this build is small.
fuzz() {
  cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
    -DAPERTURE_FUZZ_SECONDS="${APERTURE_FUZZ_SECONDS:-30}" >/dev/null
  cmake --build build-fuzz --target fuzzers --parallel "${APERTURE_JOBS:-$(nproc)}"
  ctest --test-dir build-fuzz --output-on-failure -j "${APERTURE_JOBS:-$(nproc)}"
}

case "${1:-}" in
  build)
    build ;;
  render)
    build
    mkdir -p out
    build/aperture render scenes/sampleScene.txt \
      --time-limit "${APERTURE_RENDER_SECONDS:-60}" \
      -o out/sampleScene.exr -o out/sampleScene.png --stats out/sampleScene.json
    echo "quickstart: wrote out/sampleScene.exr, out/sampleScene.png, out/sampleScene.json" ;;
  test)
    build
    status=0
    ctest --test-dir build --output-on-failure --timeout 900 -j "${APERTURE_JOBS:-$(nproc)}" || status=$?
    fuzz || status=$?
    # CTest lists a test whose tool is missing as Skipped; pytest wrote the reason to the log.
    if grep -h '^SKIPPED \[' build/Testing/Temporary/LastTest.log 2>/dev/null | sort -u | sed 's/^/quickstart: /'; then
      echo "quickstart: the tests above were skipped (CTest lists them as Skipped)"
    fi
    exit "$status" ;;
  fuzz)
    install_missing
    fuzz ;;
  *)
    sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
    exit 2 ;;
esac
