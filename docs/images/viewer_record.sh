#!/usr/bin/env bash
# Records docs/images/viewer.gif: `aperture view` on the sample scene under Xvfb, driven by a
# script, each frame the viewer's own capture of the image it presented (the Xvfb test
# checks that this equals the window's pixels), captioned with what the title bar says,
# assembled with ImageMagick. Needs xvfb, imagemagick and fonts-dejavu-core (offline only:
# not part of CI).  usage: docs/images/viewer_record.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
aperture=${1:-build}/tracer/cli/aperture
size=240
work=$(mktemp -d)
trap 'kill $xvfb_pid 2>/dev/null; rm -rf "$work"' EXIT

script="" captions=() delays=() n=0
shot() {  # shot CAPTION DELAY_CS: capture the current image as the next frame
  n=$((n + 1))
  script+="capture $work/f$(printf %03d $n).ppm; "
  captions+=("$1")
  delays+=("$2")
}
for spp in 1 2 4 8 16 32 64; do
  script+="wait-spp $spp; "; shot "path tracing, $spp spp" 45
done
# Orbit 4 degrees a step (16 pixels of drag), left then right; each step restarts the
# accumulation. The room is open towards the camera, so the swing stays within +-16 degrees.
for dx in 16 16 16 16 -16 -16 -16 -16 -16 -16 -16 -16; do
  script+="orbit $dx 0; wait-spp 2; "; shot "orbit (mouse drag), 2 spp" 15
done
for i in 1 2 3; do script+="zoom 1; wait-spp 2; "; shot "zoom (wheel), 2 spp" 15; done
for spp in 8 32; do script+="wait-spp $spp; "; shot "orbit, $spp spp" 45; done
script+="key i; "
for spp in 2 16; do script+="wait-spp $spp; "; shot "I: direct lighting, $spp spp" 60; done
script+="key i; key f; "
for spp in 4 16 64; do script+="wait-spp $spp; "; shot "F: depth of field, $spp spp" 60; done
script+="quit"

Xvfb -displayfd 3 -screen 0 ${size}x${size}x24 -nolisten tcp 3>"$work/display" 2>/dev/null &
xvfb_pid=$!
until [[ -s $work/display ]]; do sleep 0.1; done
DISPLAY=":$(head -n1 "$work/display")" "$aperture" view scenes/sampleScene.txt \
  --res ${size}x${size} --batch-spp 1 --quiet --script "$script"

frames=()
for i in $(seq $n); do
  f=$work/f$(printf %03d "$i")
  convert "$f.ppm" -background '#202020' -fill white -font DejaVu-Sans -pointsize 13 \
    -gravity south -splice 0x22 -annotate +0+4 "${captions[$((i - 1))]}" "$f.png"
  frames+=(-delay "${delays[$((i - 1))]}" "$f.png")
done
frames[-2]=250  # hold the last frame
convert -loop 0 "${frames[@]}" -layers Optimize docs/images/viewer.gif
ls -l docs/images/viewer.gif
