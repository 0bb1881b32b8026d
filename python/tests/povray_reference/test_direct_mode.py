"""Mode 1 (direct + specular): direct_scene.txt by `aperture render --integrator direct` and by
POV-Ray without radiosity agree in every 8x8 block and channel within 4 sigma + 1e-3 L + G, G
the reference's own edge error (POV-Ray on a 6x6 grid of pixel centres against a 4x4 grid).

Why G: a deterministic grid of K x K centres misplaces an edge's pixel coverage by up to 1/(2K)
pixel whatever the light quality. Here the floor's front edge and the wall's top fall just past
a sub-pixel centre for K = 4 and K = 8 alike, which put two block rows 1% low: 8 sigma once the
light sampling's noise dropped (bench/NOTES.md, "Light sampling"). On the same renders a tracer
image scaled by 1.005 fails this test (6% of blocks), by 1.01 fails 16%."""
import json
import os

from aperture_tools import povray_reference

HERE = os.path.dirname(os.path.abspath(__file__))


def test_direct_mode_agrees_with_povray_per_block(aperture_binary, tmp_path):
    tmp = str(tmp_path)
    status = povray_reference.main([os.path.join(HERE, "direct_scene.txt"), "--mode", "direct", "--out", tmp,
                                    "--res", "64x64", "--spp", "512", "--supersample", "6",
                                    "--supersample-check", "4", "--light-samples", "8",
                                    "--aperture", aperture_binary])
    s = json.load(open(os.path.join(tmp, "summary.json")))
    assert status == 0 and s["pass"], ("every block within 4 sigma + 1e-3 L + G (largest z %.2f, %.1f%% of blocks "
          "within, %.1f%% without G)" % (s["z_max"], 100 * s["blocks_within_4sigma_1e-3"],
                                        100 * s["blocks_within_4sigma_1e-3_exact_reference"]))
    # The image mean is dominated by the emitter's edge pixels (radiance 40 next to 0.03), so
    # it carries the same grid error: allowed 1% plus the two grids' difference.
    allowed = 0.01 + s["image_mean_grid_rel_diff"]
    assert abs(s["image_mean_rel_diff"]) < allowed, "image means within %.4f (%.4f)" % (allowed, s["image_mean_rel_diff"])
