"""Camera and geometry: thin emissive axis markers (markers.txt) by Aperture and by POV-Ray.

Emitters are seen directly, so a pixel's value is its coverage. Per colour channel the
silhouettes must agree to 0.25 pixel: centroid shift <= 0.25 px, and the mean edge
displacement |area difference| / perimeter <= 0.25 px. Handedness: the +x marker (red) lies to
the right of the +y marker (green) in both images, and the sample scene's red wall (x = -5)
is on the left in POV-Ray's image."""
import os
import subprocess

import numpy as np

from aperture_tools import REPOSITORY_ROOT as ROOT
from aperture_tools import images, povray_reference

HERE = os.path.dirname(os.path.abspath(__file__))


def test_markers_agree_in_position_and_handedness(aperture_binary, tmp_path):
    tmp = str(tmp_path)
    aperture = aperture_binary
    povray_reference.main([os.path.join(HERE, "markers.txt"), "--mode", "direct", "--out", tmp, "--spp", "256",
                           "--supersample", "8", "--light-samples", "1", "--aperture", aperture])
    a = images.read_exr(os.path.join(tmp, "aperture.exr")).rgb
    p = images.box_downsample(images.read_exr(os.path.join(tmp, "povray.exr")).rgb, 8)
    ys, xs = np.mgrid[0:a.shape[0], 0:a.shape[1]] + 0.5
    centroids = {}
    for c, colour in enumerate("RGB"):
        stats = {}
        for name, im in (("aperture", a), ("povray", p)):
            m = im[:, :, c]
            area = m.sum()
            gy, gx = np.gradient(m)
            stats[name] = (area, (m * xs).sum() / area, (m * ys).sum() / area, np.hypot(gx, gy).sum())
        (aa, ax, ay, perimeter), (pa, px, py, _) = stats["aperture"], stats["povray"]
        shift = float(np.hypot(ax - px, ay - py))
        edge = float(abs(aa - pa) / perimeter)
        assert shift <= 0.25, "channel %s: centroid shift %.3f px <= 0.25" % (colour, shift)
        assert edge <= 0.25, ("channel %s: mean edge displacement %.4f px <= 0.25 (areas %.2f, %.2f px)" % (colour, edge, aa, pa))
        centroids[colour] = (ax, px)
    assert centroids["R"][0] > centroids["G"][0] and centroids["R"][1] > centroids["G"][1], \
        "the +x marker is right of the +y marker in both images"

    # The sample scene in POV-Ray, direct light only: the red wall stays on the left.
    pov = os.path.join(tmp, "sample.pov")
    subprocess.run([aperture, "convert", os.path.join(ROOT, "scenes", "sampleScene.txt"), "--to", "pov", "--mode",
                    "direct", "--res", "40x40", "--light-samples", "2", "-o", pov, "--quiet"], check=True)
    povray_reference.render_povray(pov, os.path.join(tmp, "sample.exr"), 40, 40, 2)
    s = images.read_exr(os.path.join(tmp, "sample.exr")).rgb
    left, right = s[10:30, 1:5].mean(axis=(0, 1)), s[10:30, 35:39].mean(axis=(0, 1))
    assert left[0] > 2 * left[1] and right[1] > 2 * right[0], ("sample scene: red wall left, green wall right (left %s, right %s)"
          % (np.round(left, 3), np.round(right, 3)))
