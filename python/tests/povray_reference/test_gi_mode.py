"""Mode 2 (global illumination): the sample scene by `aperture render` (path, max depth 3) and by
POV-Ray (light_source equivalents + radiosity, recursion_limit 2) at a CI-sized 48x48.

POV-Ray's radiosity is an irradiance cache: biased, with no statistical error bar. The
tolerance comes from measurements (converters/README.md, "Agreement"): at this size and
quality the signed median block difference was -2.9%, the median absolute block error 3.2%
and its 95th percentile 9.2% (at 64x64, 2x supersampled: -2.4%, 2.5%, 7.5%). The test allows
5% / 5% / 12%."""
import json
import os

from aperture_tools import REPOSITORY_ROOT as ROOT
from aperture_tools import povray_reference


def test_gi_mode_agrees_with_povray_radiosity(aperture_binary, tmp_path):
    tmp = str(tmp_path)
    povray_reference.main([os.path.join(ROOT, "scenes", "sampleScene.txt"), "--mode", "gi", "--out", tmp,
                           "--res", "48x48", "--spp", "512", "--max-depth", "3", "--supersample", "1",
                           "--light-samples", "6", "--radiosity", "400,0.3,0.02",
                           "--aperture", aperture_binary])
    s = json.load(open(os.path.join(tmp, "summary.json")))
    assert abs(s["block_rel_diff_median"]) <= 0.05, "signed median block difference within 5%% (%.4f)" \
        % s["block_rel_diff_median"]
    assert s["block_rel_err_p50"] <= 0.05, "median block error <= 5%% (%.4f)" % s["block_rel_err_p50"]
    assert s["block_rel_err_p95"] <= 0.12, "95th-percentile block error <= 12%% (%.4f)" % s["block_rel_err_p95"]
