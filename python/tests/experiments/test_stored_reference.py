"""An experiment measured against a stored independent reference (validation/references/,
`reference = { stored = "NAME" }`): the file's checks, and on the default device (lavapipe
here) the point of it: a biased variant's error stops at a floor while the unbiased one keeps
falling, which an Aperture reference of the same estimator cannot show."""
import json
import os
import subprocess

import numpy as np
import pytest

from .experiment_helpers import CLI, EXAMPLES, ROOT, write_experiment
from aperture_tools import image_metrics, images
from aperture_tools.experiments import experiment_file
from aperture_tools.references import manifest

MANIFEST = os.path.join(ROOT, "validation", "references", "manifest.txt")


def _experiment(tmp_path, scene_lines, variant_lines="", render_lines=""):
    return write_experiment(str(tmp_path), """
        name = "s"
        output = "out"
        %s
        [[scene]]
        %s
        [variant.a]
        %s
        [budget]
        spp = [4, 16]
    """ % (render_lines, scene_lines, variant_lines))


def _error(path):
    with pytest.raises(experiment_file.ExperimentError) as e:
        experiment_file.load(path)
    return str(e.value)


def test_manifest_reads_every_stored_reference():
    refs = manifest.read()
    assert "sample_scene" in refs and "dof_far_focus" in refs
    for r in refs.values():
        assert os.path.exists(r.exr) and os.path.exists(r.scene), r.name
        assert r.width > 0 and r.height > 0 and r.max_depth > 0


def test_stored_reference_sets_scene_resolution_and_depth(tmp_path):
    e = experiment_file.load(_experiment(tmp_path, 'reference = { stored = "sample_scene" }',
                                         variant_lines="max-depth = 3"))
    scene = e.scenes[0]
    assert scene.file == os.path.join(ROOT, "scenes", "sampleScene.txt") and scene.name == "sampleScene"
    assert e.reference_for(scene, "a") == ("exr", os.path.join(ROOT, "validation", "references", "sample_scene.exr"))
    assert scene.reference.label.startswith("Mitsuba 3") and "sample_scene" in scene.reference.label
    argv = e.jobs_list()[0].render_args
    # The manifest's resolution; the variant's depth overrides the manifest's 8.
    assert argv[argv.index("--res") + 1] == "48x48" and argv[argv.index("--max-depth") + 1] == "3"
    # The same scene named explicitly is fine.
    e = experiment_file.load(_experiment(tmp_path, 'file = "%s"\nreference = { stored = "sample_scene" }'
                                         % os.path.join(ROOT, "scenes", "sampleScene.txt")))
    assert dict(experiment_file.merge_flags(*[e.scenes[0].defaults]))["max-depth"] == "8"


def test_stored_reference_errors_name_the_key_and_the_file(tmp_path):
    msg = _error(_experiment(tmp_path, 'reference = { stored = "no_such" }'))
    assert "scene[0].reference.stored" in msg and "'no_such' is not in %s" % MANIFEST in msg and "sample_scene" in msg
    msg = _error(_experiment(tmp_path, 'reference = { stored = "sample_scene" }', render_lines='[render]\nres = "64x64"'))
    assert "[render]" in msg and "res = '64x64'" in msg and "48x48" in msg and MANIFEST + ":" in msg
    msg = _error(_experiment(tmp_path, 'reference = { stored = "sample_scene" }', variant_lines='res = "32x32"'))
    assert "variant.a" in msg and "48x48" in msg
    msg = _error(_experiment(tmp_path, 'flags = { res = "16x16" }\nreference = { stored = "sample_scene" }'))
    assert "scene[0].flags" in msg
    msg = _error(_experiment(tmp_path, 'file = "scene.txt"\nreference = { stored = "sample_scene" }'))
    assert "scene[0].file" in msg and "is not the scene of stored reference 'sample_scene'" in msg
    msg = _error(_experiment(tmp_path, 'reference = { stored = "sample_scene", spp = 64 }'))
    assert "takes only 'manifest' and 'label'" in msg
    msg = _error(_experiment(tmp_path, 'reference = { stored = "sample_scene", exr = "x.exr" }'))
    assert "give one of" in msg
    msg = _error(_experiment(tmp_path, 'reference = { stored = 3 }'))
    assert "scene[0].reference.stored" in msg
    msg = _error(_experiment(tmp_path, 'reference = { stored = "sample_scene", manifest = "none.txt" }'))
    assert "scene[0].reference.manifest" in msg and "none.txt" in msg
    bad = tmp_path / "bad_manifest.txt"
    bad.write_text("# comment\nx | y | 32x32\n")
    msg = _error(_experiment(tmp_path, 'reference = { stored = "x", manifest = "bad_manifest.txt" }'))
    assert "%s:2" % bad in msg and "expected 10" in msg
    msg = _error(_experiment(tmp_path, 'file = "scene.txt"\nreference = { exr = "x.exr", manifest = "m.txt" }'))
    assert "'manifest' goes with 'stored' only" in msg
    msg = _error(_experiment(tmp_path, 'name = "nofile"'))
    assert "missing key 'file'" in msg


def test_reference_noise_is_the_mean_variance():
    rgb = np.full((2, 2, 3), 0.5)
    var = np.full((2, 2, 3), 0.01)
    var[0, 0, 0] = np.nan  # left out, as non-finite values are
    mse, rel = image_metrics.reference_noise(rgb, var)
    assert mse == pytest.approx(0.01) and rel == pytest.approx(0.01 / (0.25 + 0.01))
    assert all(np.isnan(image_metrics.reference_noise(rgb, None)))


def test_example_uses_a_stored_reference():
    e = experiment_file.load(os.path.join(EXAMPLES, "stored_reference.toml"))
    assert e.scenes[0].reference.stored.name == "sample_scene"
    assert {dict(e.base_flags(e.scenes[0], v)).get("res") for v in e.variants} == {"48x48"}


FLOOR = """
    name = "floor"
    output = "out"
    [[scene]]
    name = "inside"
    reference = { stored = "inside_sphere_light" }
    [variant.path]
    [variant.direct]
    max-depth = 1
    [budget]
    spp = [4, 16, 64]
"""


def test_biased_variant_shows_a_floor_unbiased_keeps_falling(aperture_binary, tmp_path):
    """inside_sphere_light (32x32, Mitsuba 16 x 128 spp): at max-depth 1 the wall gets only
    direct light (0.5 against the reference's 0.9588 at depth 8, the scene's closed form), a
    bias no number of samples removes; the depth-8 variant converges to Mitsuba."""
    exp = write_experiment(str(tmp_path), FLOOR)
    env = dict(os.environ, APERTURE_BINARY=aperture_binary)
    r = subprocess.run(CLI + ["run", exp, "--no-report"], capture_output=True, text=True, timeout=240, env=env)
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "out" / "results.json") as f:
        rows = {(row["variant"], row["budget"]): row for row in json.load(f)["rows"]}
    for row in rows.values():
        assert row["status"] == "ok" and row["width"] == 32 and row["height"] == 32, row
        assert row["reference"].startswith("Mitsuba 3") and "inside_sphere_light" in row["reference"]
    assert rows[("path", 4)]["max_depth"] == 8 and rows[("direct", 4)]["max_depth"] == 1
    path = [rows[("path", s)]["rel_mse"] for s in (4, 16, 64)]
    direct = [rows[("direct", s)]["rel_mse"] for s in (4, 16, 64)]
    print("relMSE at 4, 16, 64 spp: path %s, depth 1 %s" % (path, direct))
    # Unbiased: about 1/spp (16x from 4 to 64 spp; 5x leaves room for noise).
    assert path[2] < path[0] / 5 and path[2] < path[1]
    # Biased: the floor. From 16 to 64 spp it falls by less than a third, while the unbiased
    # one falls about 4x; at 64 spp it is more than 5x the unbiased error.
    assert direct[2] > direct[1] * 2 / 3 and direct[2] > 5 * path[2]
    # The floor is the squared bias: the image means' difference, relative as relMSE is.
    ref = images.read_exr(manifest.read()["inside_sphere_light"].exr)
    test = images.read_exr(str(tmp_path / "out" / rows[("direct", 64)]["image"]))
    bias2 = np.mean((test.rgb.mean() - ref.rgb) ** 2 / (ref.rgb ** 2 + image_metrics.REL_MSE_EPSILON))
    assert direct[2] == pytest.approx(bias2, rel=0.25)
    # The per-pixel test sees it; the unbiased variant passes.
    assert rows[("path", 64)]["pixel_test_passed"] and not rows[("direct", 64)]["pixel_test_passed"]
    # The reference's own noise (its variance layer, 16 runs) is far below both curves here.
    floor = rows[("path", 64)]["reference_rel_mse"]
    assert 0 < floor < path[2] / 10
    assert floor == pytest.approx(image_metrics.reference_noise(ref.rgb, ref.variance)[1])
