"""`aperture experiment run` end to end on the default device (lavapipe here): the sample
scene at 16x16, path against direct, a few spp, through the binary's dispatch."""
import json
import os
import subprocess

from .experiment_helpers import ROOT, write_experiment

TINY = """
    name = "tiny"
    output = "out"
    [render]
    res = "16x16"
    [[scene]]
    name = "sample"
    file = "%s"
    reference = { spp = 256, seed = 99 }
    [variant.path]
    integrator = "path"
    [variant.direct]
    integrator = "direct"
    [budget]
    spp = [1, 4, 16]
    seeds = [0]
"""


def test_dispatch_usage(aperture_binary):
    r = subprocess.run([aperture_binary, "experiment", "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "aperture experiment run FILE" in r.stdout
    r = subprocess.run([aperture_binary, "experiment"], capture_output=True, text=True)
    assert r.returncode == 2 and "run" in r.stderr
    r = subprocess.run([aperture_binary, "--help"], capture_output=True, text=True)
    assert "experiment" in r.stdout


def test_tiny_experiment(aperture_binary, tmp_path):
    exp = write_experiment(str(tmp_path), TINY % os.path.join(ROOT, "scenes", "sampleScene.txt"))
    env = dict(os.environ)
    env.pop("APERTURE_BINARY", None)  # the dispatch sets it to the binary itself
    r = subprocess.run([aperture_binary, "experiment", "run", exp], capture_output=True, text=True, timeout=240, env=env)
    assert r.returncode == 0, r.stderr
    assert "aperture = %s" % os.path.realpath(aperture_binary) in r.stderr
    assert "7 to run" in r.stderr and "ETA done" in r.stderr
    out = str(tmp_path / "out")
    with open(os.path.join(out, "results.json")) as f:
        rows = {(row["variant"], row["budget"]): row for row in json.load(f)["rows"]}
    assert len(rows) == 6
    for (variant, spp), row in rows.items():
        assert row["status"] == "ok", row
        assert row["spp"] == spp and row["width"] == 16 and row["height"] == 16
        assert row["integrator"] == variant and row["seconds"] > 0 and row["device"]
        assert row["non_finite"] == 0 and row["nonfinite_samples"] == 0
        assert 0 <= row["pixel_pass_fraction"] <= 1 and 0 <= row["pixel_p_value"] <= 1
    # Path tracing converges to the path-traced reference: about 1/spp (16x from 1 to 16 spp).
    assert rows[("path", 16)]["rel_mse"] < rows[("path", 1)]["rel_mse"] / 4
    assert rows[("path", 16)]["mse"] < rows[("path", 4)]["mse"]
    # Direct lighting misses the indirect light: at 16 spp it is further from the reference.
    assert rows[("direct", 16)]["mse"] > rows[("path", 16)]["mse"]
    assert os.path.getsize(os.path.join(out, "report", "plots", "sample_rel_mse_vs_spp.svg")) > 1000
    assert os.path.exists(os.path.join(out, "report", "index.html"))
    # Resumed: nothing to do.
    r = subprocess.run([aperture_binary, "experiment", "run", exp, "--no-report"], capture_output=True, text=True,
                       timeout=120, env=env)
    assert r.returncode == 0 and "7 finished before, 0 to run" in r.stderr
    r = subprocess.run([aperture_binary, "experiment", "list", exp], capture_output=True, text=True, timeout=60, env=env)
    assert r.returncode == 0 and "7 of 7 jobs finished" in r.stdout
