"""A per-pixel test where an image lacks the variance it needs (a --sampler sobol or stratified
render, POV-Ray, a Mitsuba run without replicas) is n/a, with the reason, in compare(), the CSV,
the report and `experiment compare`; across seed replicas it is a real test again, which passes
for an unbiased estimator and fails for a biased one."""
import csv
import math
import os
import subprocess

import numpy as np
import pytest

from .experiment_helpers import CLI, FAKE, write_experiment
from aperture_tools import image_metrics, images

SOBOL_NOTE = "omitted: under the sobol sampler the samples of a pixel are not independent"


def _truth():
    return np.random.default_rng(5).uniform(0.1, 1.0, (16, 16, 3))


def _sobol_like(rng, truth, spp=64, bias=0.0):
    """A render without a variance layer, marked as the renderer marks it."""
    mean = truth + bias + rng.normal(0.0, math.sqrt(0.04 / spp), truth.shape)
    return images.Image(mean, None, spp, {"aperture:sampler": "sobol", "aperture:variance": SOBOL_NOTE})


def _reference(rng, truth, spp=4096):
    return images.Image(truth + rng.normal(0.0, math.sqrt(0.04 / spp), truth.shape),
                        np.full(truth.shape, 0.04 / spp), spp)


def test_an_image_without_variance_is_not_applicable_with_the_reason():
    rng, truth = np.random.default_rng(6), _truth()
    ref = _reference(rng, truth)
    m = image_metrics.compare(_sobol_like(rng, truth), ref)
    assert m["pixel_test_passed"] == "n/a" and m["pixel_pass_fraction"] == "n/a"
    assert "sobol sampler" in m["pixel_test_note"] and "seed replicas" in m["pixel_test_note"]
    # The error metrics are still there.
    assert m["rel_mse"] > 0
    # Treated as exact, the same image fails for its own noise: the FAIL no renderer earned.
    assert not image_metrics.pixel_test(_sobol_like(rng, truth), ref)["passed"]
    # An unmarked image without variance (POV-Ray, one Mitsuba run) is n/a as the reference too.
    pov = images.Image(truth, None, 0, {})
    why = image_metrics.compare(_reference(rng, truth, 256), pov)["pixel_test_note"]
    assert why.startswith("the reference has no variance layer") and "reference:exact" in why
    # One that says it is exact is tested.
    exact = images.Image(truth, None, 0, {"reference:exact": "1"})
    assert image_metrics.compare(_reference(rng, truth, 256), exact)["pixel_test_passed"] is True


def test_seed_replicas_make_it_a_test_that_passes_or_fails():
    rng, truth = np.random.default_rng(7), _truth()
    ref = _reference(rng, truth)
    fair = image_metrics.replica_estimate([_sobol_like(rng, truth) for _ in range(8)])
    assert fair.spp == 8 and fair.variance is not None
    good = image_metrics.pixel_test_columns(fair, ref)
    assert good["pixel_test_passed"] is True and good["pixel_test_note"] == ""
    biased = image_metrics.replica_estimate([_sobol_like(rng, truth, bias=0.03) for _ in range(8)])
    bad = image_metrics.pixel_test_columns(biased, ref)
    assert bad["pixel_test_passed"] is False  # a FAIL the biased renderer earned
    with pytest.raises(ValueError):
        image_metrics.replica_estimate([fair])


def test_experiment_compare_says_na_and_tests_replicas(tmp_path):
    rng, truth = np.random.default_rng(8), _truth()
    ref = _reference(rng, truth)
    ref_path = str(tmp_path / "ref.exr")
    images.write_exr(ref_path, ref.rgb, ref.variance, {"aperture:spp": ref.spp})

    def write(name, bias=0.0):
        im = _sobol_like(rng, truth, bias=bias)
        p = str(tmp_path / name)
        images.write_exr(p, im.rgb, None, im.attributes)
        return p

    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [os.path.join(os.path.dirname(__file__), "..", "..")] + [os.environ.get("PYTHONPATH")])))
    one = subprocess.run(CLI + ["compare", write("s0.exr"), ref_path], capture_output=True, text=True, env=env)
    assert one.returncode == 3, one.stdout + one.stderr
    assert "n/a" in one.stderr and "sobol sampler" in one.stderr and "FAIL" not in one.stdout + one.stderr
    fair = [write("f%d.exr" % i) for i in range(6)]
    r = subprocess.run(CLI + ["compare"] + fair + [ref_path], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stdout + r.stderr
    assert '"replicas": 6' in r.stdout
    biased = [write("b%d.exr" % i, bias=0.03) for i in range(6)]
    r = subprocess.run(CLI + ["compare"] + biased + [ref_path], capture_output=True, text=True, env=env)
    assert r.returncode == 1, r.stdout + r.stderr


EXPERIMENT = """
    name = "samplers"
    output = "results"

    [[scene]]
    name = "box"
    file = "scene.txt"
    reference = { spp = 4096 }

    [variant.independent]
    sampler = "independent"

    [variant.sobol]
    sampler = "sobol"

    [budget]
    spp = [16, 64]
    seeds = [0, 1, 2, 3]
"""


def test_csv_and_report_say_na_and_show_the_replica_test(tmp_path):
    exp = write_experiment(str(tmp_path), EXPERIMENT)
    r = subprocess.run(CLI + ["run", exp, "--aperture", FAKE, "-q"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "results"
    with open(out / "results.csv") as f:
        rows = list(csv.DictReader(f))
    sobol = [row for row in rows if row["variant"] == "sobol"]
    independent = [row for row in rows if row["variant"] == "independent"]
    assert len(sobol) == 8 and len(independent) == 8
    for row in sobol:
        assert row["pixel_pass_fraction"] == "n/a" and row["pixel_test_passed"] == "n/a", row
        assert "sobol sampler" in row["pixel_test_note"]
        # The fake renderer is unbiased: across its 4 seed replicas the test passes.
        assert row["replicas"] == "4" and row["replica_pixel_test_passed"] == "True", row
    for row in independent:
        assert row["pixel_test_passed"] == "True" and row["pixel_test_note"] == ""
        assert row["replica_pixel_test_passed"] == ""
    report = (out / "report" / "index.html").read_text()
    assert "n/a" in report and "pass across 4 seed replicas" in report
    assert "pixel test n/a: the test image has no variance layer (sobol sampler" in report
    assert "0/4" not in report  # no "seeds passing 0/4" for the sobol variant


def test_the_replica_test_keeps_its_level_with_few_replicas():
    """4 Gaussian replicas against a precise reference, 60 times: Welch-Satterthwaite's dof
    rejects far more often than alpha = 1% (about 45% here); the conservative dof does not."""
    rng = np.random.default_rng(9)
    truth = np.full((8, 8, 3), 0.5)
    welch = conservative = 0
    for _ in range(60):
        est = image_metrics.replica_estimate(
            [images.Image(truth + rng.normal(0.0, 0.025, truth.shape), None, 64) for _ in range(4)])
        ref = images.Image(truth + rng.normal(0.0, 0.003, truth.shape), np.full(truth.shape, 0.003 ** 2), 4096)
        welch += not image_metrics.pixel_test(est, ref)["passed"]
        conservative += not image_metrics.pixel_test(est, ref, conservative_dof=True)["passed"]
    assert conservative <= 3 < welch, (conservative, welch)
