"""Mode 1 (direct + specular) on the scenes of scenes/validation/ that POV-Ray can express
exactly: `aperture render --integrator direct` and POV-Ray without radiosity agree in every
8x8 block and channel within 4 sigma + 1e-3 L + G (G: POV-Ray on a 4x4 against a 2x2 grid of
pixel centres, the reference's own edge error; see test_direct_mode.py).

Left out, with the reason measured in converters/README.md ("POV-Ray's exact mode on
scenes/validation/"): furnace_diffuse, furnace_mixture and branch_choice, whose emitter
encloses the camera and the scene. The converter's light equivalents light outward only
(cube faces: outward spotlights; a sphere: a point at its centre), so POV-Ray's diffuse lobes
there see no light (furnace_diffuse: 0 against the exact 0.5) or a point inside the object
(furnace_mixture: 3.5 against Aperture's 0.94). The mirror and glass furnaces pass because
their paths reach the emitter's own surface, which POV-Ray draws by its emission."""
import json
import os

import pytest

from aperture_tools import povray_reference

SCENES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "scenes", "validation")
EXPRESSIBLE = ["furnace_glass", "furnace_mirror", "inside_sphere_light", "plane_cube_light",
               "plane_sphere_light", "plane_two_lights"]


@pytest.mark.parametrize("name", EXPRESSIBLE)
def test_validation_scene_agrees_with_povray_direct(aperture_binary, tmp_path, name):
    tmp = str(tmp_path)
    status = povray_reference.main([os.path.join(SCENES, name + ".txt"), "--mode", "direct", "--out", tmp,
                                    "--res", "32x32", "--spp", "512", "--supersample", "4",
                                    "--supersample-check", "2", "--aperture", aperture_binary])
    s = json.load(open(os.path.join(tmp, "summary.json")))
    assert status == 0 and s["pass"], ("%s: every block within 4 sigma + 1e-3 L + G (largest z %.2f, %.1f%% "
                                       "of blocks within)" % (name, s["z_max"], 100 * s["blocks_within_4sigma_1e-3"]))
    allowed = 0.01 + s["image_mean_grid_rel_diff"]
    assert abs(s["image_mean_rel_diff"]) < allowed, "%s: image means within %.4f (%.4f)" % (
        name, allowed, s["image_mean_rel_diff"])
