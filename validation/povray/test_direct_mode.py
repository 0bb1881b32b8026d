#!/usr/bin/python3
"""Mode 1 (direct + specular): direct_scene.txt by `aperture render --integrator direct` and by
POV-Ray without radiosity agree in every 8x8 block and channel within 4 sigma + 1e-3 L."""
import os

from test_util import HERE, Scratch, binaries, check, finish
import povray_reference

aperture, exr2pfm = binaries()
with Scratch() as tmp:
    status = povray_reference.main([os.path.join(HERE, "direct_scene.txt"), "--mode", "direct", "--out", tmp,
                                    "--res", "64x64", "--spp", "512", "--supersample", "4", "--light-samples", "16",
                                    "--aperture", aperture, "--exr2pfm", exr2pfm])
    import json
    s = json.load(open(os.path.join(tmp, "summary.json")))
    check(status == 0 and s["pass"], "every block within 4 sigma + 1e-3 L (largest z %.2f, %.1f%% of blocks within)"
          % (s["z_max"], 100 * s["blocks_within_4sigma_1e-3"]))
    check(abs(s["image_mean_rel_diff"]) < 0.01, "image means within 1%% (%.4f)" % s["image_mean_rel_diff"])
finish()
