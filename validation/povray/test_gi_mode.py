#!/usr/bin/python3
"""Mode 2 (global illumination): the sample scene by `aperture render` (path, max depth 3) and by
POV-Ray (light_source equivalents + radiosity, recursion_limit 2) at a CI-sized 48x48.

POV-Ray's radiosity is an irradiance cache: biased, with no statistical error bar, but
deterministic here (+HR, no jitter), and Aperture at seed 0 is too. POV-Ray's own bias at these
settings is therefore measured, not assumed: Aperture agrees with Mitsuba 3 on this scene to
0.25% in the image mean (converters/README.md, "Mitsuba 3 as a reference"), and against Aperture
POV-Ray's signed median block difference is -0.76% (measured 2026-12-16 with this very test;
-2.9% on 2026-12-13, before the tracer's changes since): POV-Ray renders about 0.8% brighter.
The test bounds the signed median to that value +- 1% (Aperture's own noise in the median is
about 0.2% at 512 spp), so an Aperture 2% too bright or too dark fails; it proves it on the
same images scaled by 1.02 and 0.98. The median and 95th-percentile block errors keep their
engineering bounds (5%, 12%; measured 1.4% and 9.0%)."""
import json
import os

from test_util import ROOT, Scratch, binaries, check, finish
import imageio
import povray_reference

POVRAY_BIAS = -0.0076  # signed median block difference (Aperture - POV) / POV, measured 2026-12-16
WINDOW = 0.01

aperture, exr2pfm = binaries()
with Scratch() as tmp:
    povray_reference.main([os.path.join(ROOT, "scenes", "sampleScene.txt"), "--mode", "gi", "--out", tmp,
                           "--res", "48x48", "--spp", "512", "--max-depth", "3", "--supersample", "1",
                           "--light-samples", "6", "--radiosity", "400,0.3,0.02",
                           "--aperture", aperture, "--exr2pfm", exr2pfm])
    s = json.load(open(os.path.join(tmp, "summary.json")))
    median = s["block_rel_diff_median"]
    check(abs(median - POVRAY_BIAS) <= WINDOW, "signed median block difference %.4f within %.3f of POV-Ray's "
          "measured bias %.3f" % (median, WINDOW, POVRAY_BIAS))
    check(s["block_rel_err_p50"] <= 0.05, "median block error <= 5%% (%.4f)" % s["block_rel_err_p50"])
    check(s["block_rel_err_p95"] <= 0.12, "95th-percentile block error <= 12%% (%.4f)" % s["block_rel_err_p95"])
    # The test's power: the same Aperture image 2% brighter or darker must leave the window.
    ap, var = imageio.read_exr(os.path.join(tmp, "aperture.exr"), exr2pfm, variance=True)
    pov = imageio.read_exr(os.path.join(tmp, "povray.exr"), exr2pfm)[0]
    for scale in (1.02, 0.98):
        scaled, _, _ = povray_reference.compare(ap * scale, var * scale * scale, pov, "gi")
        shifted = scaled["block_rel_diff_median"]
        check(abs(shifted - POVRAY_BIAS) > WINDOW, "Aperture x %.2f fails the window (signed median %.4f)"
              % (scale, shifted))
finish()
