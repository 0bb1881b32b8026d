#!/usr/bin/env bash
# The viewer for real, under Xvfb: usage: view_xvfb_test.sh APERTURE APERTURE_COMPARE SCENE
#  1. without a display it says so and exits 1;
#  2. a scripted session (wait for 16 spp, save, capture) then real key presses through
#     xdotool (S saves, Q quits);
#  3. the saved EXR against `aperture render` of the same camera and spp with another seed:
#     the per-pixel Welch test must pass, and must fail against a one-bounce render (so the
#     test can tell images apart at this sample count);
#  4. the window's pixels (xwd of the screen) equal the image the viewer says it presented;
#  5. a window resized from outside (xdotool) gets a new swapchain and a letterboxed image;
#  6. one batch of 4 spp with seed 0 is bitwise the image of `aperture render --spp 4
#     --seed 0` (the counter-based RNG makes that exact): the same camera, lens included.
# Xvfb, xdotool, xwd and ImageMagick's convert are required (./quickstart.sh installs xvfb,
# xdotool, x11-apps, imagemagick).
set -euo pipefail
aperture=$1 compare=$2 scene=$3
size=128
fail() { echo "FAIL: $*" >&2; exit 1; }
for tool in Xvfb xdotool xwd python3; do
  command -v "$tool" >/dev/null || fail "$tool not found (Debian: xvfb, xdotool, x11-apps, python3)"
done
# The first convert on PATH that is ImageMagick's (another program may share the name).
imagemagick=""
for candidate in $(type -ap convert); do
  "$candidate" -version 2>/dev/null | grep -q ImageMagick && { imagemagick=$candidate; break; }
done
[[ -n $imagemagick ]] || fail "ImageMagick's convert not found (Debian: imagemagick)"

work=$(mktemp -d)
xvfb_pid="" viewer_pid=""
cleanup() {
  [[ -n $viewer_pid ]] && kill "$viewer_pid" 2>/dev/null
  [[ -n $xvfb_pid ]] && kill "$xvfb_pid" 2>/dev/null
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

# Polls up to $1 seconds for file $2 (non-empty), failing if process $3 ended first.
wait_for() {
  local deadline=$((SECONDS + $1))
  until [[ -s $2 ]]; do
    ((SECONDS < deadline)) || fail "timed out waiting for $2"
    [[ -z ${3:-} ]] || kill -0 "$3" 2>/dev/null || fail "process $3 ended before writing $2"
    sleep 0.1
  done
}

echo "== no display"
set +e
out=$(env -u DISPLAY -u WAYLAND_DISPLAY "$aperture" view "$scene" 2>&1)
rc=$?
set -e
[[ $rc == 1 && $out == *"no display"* ]] || fail "no display: exit $rc, output: $out"
echo "$out"

echo "== Xvfb"
# -displayfd: Xvfb picks a free display number and writes it once it accepts clients, so
# parallel tests never collide and there is no sleep-and-hope.
Xvfb -displayfd 3 -screen 0 256x256x24 -nolisten tcp 3>"$work/display" 2>"$work/xvfb.log" &
xvfb_pid=$!
wait_for 20 "$work/display" "$xvfb_pid"
export DISPLAY=":$(head -n1 "$work/display")"
echo "DISPLAY=$DISPLAY"

echo "== viewer: scripted, then xdotool keys"
"$aperture" view "$scene" --res ${size}x${size} --spp 16 --batch-spp 4 --save-prefix "$work/key" \
  --script "wait-spp 16; save $work/script.exr; capture $work/shown.ppm" &
viewer_pid=$!
wait_for 60 "$work/shown.ppm" "$viewer_pid"
xwd -root -silent > "$work/screen.xwd"
# No window manager: focus follows the pointer, so put it on the window, then press S.
xdotool mousemove 5 5 key s
wait_for 20 "$work/key.1.png" "$viewer_pid"
xdotool key q
for _ in $(seq 100); do kill -0 "$viewer_pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$viewer_pid" 2>/dev/null && fail "the viewer did not quit on Q"
wait "$viewer_pid" || fail "the viewer exited with status $?"
viewer_pid=""
cmp "$work/script.exr" "$work/key.1.exr" || fail "the S key's EXR differs from the script's save"

echo "== the saved image against aperture render (16 spp, another seed)"
"$aperture" render "$scene" --res ${size}x${size} --spp 16 --seed 1000 -o "$work/render.exr" --quiet
"$compare" "$work/script.exr" "$work/render.exr" --out-dir "$work/cmp" ||
  fail "the viewer's image is not statistically equal to aperture render's"
"$aperture" render "$scene" --res ${size}x${size} --spp 16 --max-depth 1 -o "$work/direct.exr" --quiet
if "$compare" "$work/script.exr" "$work/direct.exr" --out-dir "$work/cmp" >"$work/control.txt"; then
  cat "$work/control.txt"
  fail "negative control: a one-bounce render passed the comparison, so the test has no power"
fi
echo "negative control (max-depth 1) fails the comparison, as it must"

echo "== the W key: the viewer switches to the wavefront through the integrator interface"
"$aperture" view "$scene" --res ${size}x${size} --spp 16 --batch-spp 4 \
  --script "key w; wait-spp 16; save $work/wavefront.exr; quit" 2>"$work/wavefront.log" ||
  fail "the viewer with the W key exited with status $?"
grep -q "view: renderer wavefront" "$work/wavefront.log" || fail "W did not switch: $(cat "$work/wavefront.log")"
"$compare" "$work/wavefront.exr" "$work/render.exr" --out-dir "$work/cmp" ||
  fail "the viewer's wavefront image is not statistically equal to aperture render's"
# W is refused, with a warning naming both flags, where the other flags need the megakernel.
"$aperture" view "$scene" --res 16x16 --spp 1 --regenerate on \
  --script "key w; wait-spp 1; quit" 2>"$work/refused.log" || fail "the refused W ended the viewer"
grep -q "W: --regenerate on does not work with --renderer wavefront" "$work/refused.log" ||
  fail "W with --regenerate on: $(cat "$work/refused.log")"

echo "== the window's pixels"
# ImageMagick reads the X window dump (-strip: no comment line in the PPM it writes).
"$imagemagick" "xwd:$work/screen.xwd" -strip -depth 8 "ppm:$work/screen.ppm" ||
  fail "ImageMagick could not read the window dump"
python3 - "$work/screen.ppm" "$work/shown.ppm" <<'PY'
import sys

def read_ppm(path):
    data = open(path, "rb").read()
    magic, w, h, maxval, rest = data.split(maxsplit=4)
    assert magic == b"P6" and maxval == b"255"
    w, h = int(w), int(h)
    return w, h, [[tuple(rest[3 * (y * w + x):3 * (y * w + x) + 3]) for x in range(w)] for y in range(h)]

sw, sh, screen = read_ppm(sys.argv[1])
pw, ph, shown = read_ppm(sys.argv[2])
if sw < pw or sh < ph:
    sys.exit(f"screen {sw}x{sh} is smaller than the presented {pw}x{ph}")
# Without a window manager the window sits at the screen's top-left corner.
sw, sh, screen = pw, ph, [row[:pw] for row in screen[:ph]]
diff = max(abs(a - b) for rs, rp in zip(screen, shown) for ps, pp in zip(rs, rp) for a, b in zip(ps, pp))
mean = sum(sum(p) for r in screen for p in r) / (3 * sw * sh)
print(f"window {sw}x{sh}: mean level {mean:.1f}, max difference from the presented image {diff}")
if mean < 10:
    sys.exit("the window is black")
if diff > 1:
    sys.exit("the window does not show the presented image")
PY
echo "== resize from outside"
"$aperture" view "$scene" --res ${size}x${size} --spp 4 --batch-spp 4 --quiet \
  --script "wait-spp 4; save $work/one.exr; wait-size 200 100; capture $work/resized.ppm; quit" &
viewer_pid=$!
xdotool search --sync --name 'aperture view' windowsize %@ 200 100
for _ in $(seq 300); do kill -0 "$viewer_pid" 2>/dev/null || break; sleep 0.1; done
wait "$viewer_pid" || fail "the resized viewer exited with status $?"
viewer_pid=""
python3 - "$work/resized.ppm" <<'PY'
import sys
data = open(sys.argv[1], "rb").read()
magic, w, h, maxval, rest = data.split(maxsplit=4)
w, h = int(w), int(h)
if (w, h) != (200, 100):
    sys.exit(f"resized frame is {w}x{h}, expected 200x100")
def column_mean(x):
    return sum(sum(rest[3 * (y * w + x):3 * (y * w + x) + 3]) for y in range(h)) / (3 * h)
# 128x128 fitted into 200x100 is 100x100 at x = 50: black bars on both sides.
bars, image = column_mean(10) + column_mean(189), column_mean(100)
print(f"resized 200x100: bar level {bars:.1f}, image column level {image:.1f}")
if bars != 0 or image < 10:
    sys.exit("the resized window is not letterboxed")
PY
echo "== one batch against aperture render with its seed: exactly equal"
"$aperture" render "$scene" --res ${size}x${size} --spp 4 --seed 0 -o "$work/render4.exr" --quiet
"$compare" "$work/one.exr" "$work/render4.exr" --out-dir "$work/cmp" >"$work/exact.txt" || true
grep -qx 'MSE 0' "$work/exact.txt" || { cat "$work/exact.txt"; fail "one batch differs from aperture render --seed 0"; }
echo "MSE 0"
echo "PASS"
