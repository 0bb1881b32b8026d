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

from aperture_tools import REPOSITORY_ROOT as ROOT
from aperture_tools import images, povray_reference

POVRAY_BIAS = -0.0076  # signed median block difference (Aperture - POV) / POV, measured 2026-12-16
WINDOW = 0.01


def test_gi_mode_agrees_with_povray_radiosity(aperture_binary, tmp_path):
    tmp = str(tmp_path)
    povray_reference.main([os.path.join(ROOT, "scenes", "sampleScene.txt"), "--mode", "gi", "--out", tmp,
                           "--res", "48x48", "--spp", "512", "--max-depth", "3", "--supersample", "1",
                           "--light-samples", "6", "--radiosity", "400,0.3,0.02",
                           "--aperture", aperture_binary])
    s = json.load(open(os.path.join(tmp, "summary.json")))
    median = s["block_rel_diff_median"]
    assert abs(median - POVRAY_BIAS) <= WINDOW, \
        "signed median block difference %.4f within %.3f of POV-Ray's measured bias %.3f" % (median, WINDOW, POVRAY_BIAS)
    assert s["block_rel_err_p50"] <= 0.05, "median block error <= 5%% (%.4f)" % s["block_rel_err_p50"]
    assert s["block_rel_err_p95"] <= 0.12, "95th-percentile block error <= 12%% (%.4f)" % s["block_rel_err_p95"]
    # The test's power: the same Aperture image 2% brighter or darker must leave the window.
    ap = images.read_exr(os.path.join(tmp, "aperture.exr"))
    pov = images.read_exr(os.path.join(tmp, "povray.exr")).rgb
    for scale in (1.02, 0.98):
        scaled, _, _ = povray_reference.compare(ap.rgb * scale, ap.variance * scale * scale, pov, "gi")
        shifted = scaled["block_rel_diff_median"]
        assert abs(shifted - POVRAY_BIAS) > WINDOW, \
            "Aperture x %.2f fails the window (signed median %.4f)" % (scale, shifted)
