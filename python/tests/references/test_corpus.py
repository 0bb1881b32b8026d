"""The corpus cross-check (aperture_tools.references.corpus) on the upstream scenes copied into
scenes/upstream/, at CI size: the two that agree with Mitsuba 3 agree (one has an ellipsoid, a
tessellated sphere in Mitsuba), the black one is black with the renderer's warning saying why,
the empty one is not loadable with the parser's error; and the verdict logic on synthetic
images (a 2% bias differs). The whole corpus: docs/validation-corpus.md."""
import os
import subprocess

import numpy as np
import pytest

from aperture_tools import REPOSITORY_ROOT as ROOT
from aperture_tools.references import corpus
from ..test_mitsuba_xml import find_mitsuba

UPSTREAM = os.path.join(ROOT, "scenes", "upstream")


def test_block_stats_see_a_bias_and_ignore_noise():
    rng = np.random.default_rng(4)
    truth = rng.uniform(0.2, 1.0, (32, 32, 3))
    noisy = truth + rng.normal(0.0, 0.002, truth.shape)
    same = corpus.block_stats(noisy, truth)
    assert same["block_rel_mse"] < corpus.BLOCK_REL_MSE
    assert all(abs(r - 1.0) < corpus.MEAN_TOLERANCE for r in same["mean_ratio"])
    biased = corpus.block_stats(truth * 1.02, truth)
    assert all(r == pytest.approx(1.02) for r in biased["mean_ratio"])
    assert biased["worst_block"] == pytest.approx(0.02, rel=1e-6)


def test_ci_subset(aperture_binary, tmp_path):
    mitsuba, missing = find_mitsuba()
    if mitsuba is None:
        pytest.skip("the corpus cross-check needs Mitsuba 3: " + missing)
    names = ["pr12-sampleScene", "pr25-sampleScene", "pr20-simpleScene", "pr25-error"]
    table = str(tmp_path / "table.md")
    r = subprocess.run(["/usr/bin/python3", "-m", "aperture_tools.references.corpus"] +
                       [os.path.join(UPSTREAM, n + ".txt") for n in names] +
                       ["--out", str(tmp_path), "--res", "16x16", "--spp", "512", "--mitsuba-spp", "64",
                        "--runs", "4", "--aperture", aperture_binary, "--mitsuba", mitsuba, "--table", table],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    import json
    rows = {row["name"]: row for row in json.load(open(tmp_path / "corpus.json"))}
    for name in ("pr12-sampleScene", "pr25-sampleScene"):
        assert rows[name]["verdict"].startswith("agree"), rows[name]
    assert any("ellipsoids" in a for a in rows["pr25-sampleScene"]["approximations"])
    assert rows["pr20-simpleScene"]["verdict"] == "black"
    assert "no object wears an emitting material" in rows["pr20-simpleScene"]["why"]
    assert rows["pr25-error"]["verdict"] == "not loadable" and "empty scene file" in rows["pr25-error"]["why"]
    text = open(table).read()
    assert text.count("\n| `") == len(names)
