"""aperture_tools.experiments.time_to_error: the interpolation, the EXR reader that stands in
for OpenImageIO on the GPU machine, and one tiny run on the default device (lavapipe here)."""
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

from aperture_tools import images
from aperture_tools.experiments import time_to_error

from .experiment_helpers import ROOT


def test_interpolates_in_log_log_between_the_renders_around_the_target():
    # relMSE = 1 / t exactly: log-log interpolation recovers t = 1 / target.
    pts = [(1.0, 1.0), (4.0, 0.25), (16.0, 1.0 / 16)]
    t, how = time_to_error.time_to_target(pts, 0.1)
    assert how == "interpolated" and t == pytest.approx(10.0)
    t, how = time_to_error.time_to_target(pts, 0.01)  # past the last render
    assert how == "extrapolated" and t == pytest.approx(100.0)
    t, how = time_to_error.time_to_target(pts, 2.0)  # the first render is already below
    assert how == "extrapolated" and t == pytest.approx(0.5)
    t, how = time_to_error.time_to_target([(1.0, -1e-6)], 0.1)  # all noise: nothing to say
    assert how == "no data" and math.isnan(t)


def test_tiny_run_on_the_default_device(aperture_binary, tmp_path):
    scene = os.path.join(ROOT, "scenes", "sampleScene.txt")
    ref = str(tmp_path / "ref.exr")
    out = str(tmp_path / "tte.json")
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python"))
    r = subprocess.run([sys.executable, "-m", "aperture_tools.experiments.time_to_error", scene,
                        "--reference", ref, "--reference-spp", "256", "--res", "8x8", "--spp", "2,8,32",
                        "--target", "0.05", "--variant", "independent/area", "--variant", "sobol/solid-angle",
                        "--aperture", aperture_binary, "--json", out, "--work", str(tmp_path / "work")],
                       capture_output=True, text=True, env=env, timeout=240)
    assert r.returncode == 0, r.stderr
    assert "independent/area" in r.stdout and "sobol/solid-angle" in r.stdout
    result = json.load(open(out))
    assert result["reference_noise_rel_mse"] > 0  # the reference's own noise, taken off
    for v in result["variants"]:
        assert [x["spp"] for x in v["renders"]] == [2, 8, 32]
        assert all(x["seconds"] > 0 and x["samples_per_second"] > 0 for x in v["renders"])
        # 16x more samples: the error drops (by 16x in expectation; noisy at 8x8).
        assert v["renders"][-1]["rel_mse"] < v["renders"][0]["rel_mse"]
        assert v["time_to_target"] > 0 and v["how"] in ("interpolated", "extrapolated")
    # The stand-in reader gives OpenImageIO's values, variance included.
    if images.oiio is not None:
        exr = str(tmp_path / "work" / "independent_area_8.exr")
        rgb, var = time_to_error._read_exr_minimal(exr)
        img = images.read_exr(exr)
        assert np.array_equal(rgb, img.rgb) and np.array_equal(var, img.variance)


def test_variants_name_sampler_light_sampling_and_adaptive():
    assert time_to_error.variant_flags("independent/area") == [
        "--sampler", "independent", "--light-sampling", "area"]
    assert time_to_error.variant_flags("sobol") == ["--sampler", "sobol"]
    assert time_to_error.variant_flags("independent/solid-angle/adaptive") == [
        "--sampler", "independent", "--light-sampling", "solid-angle", "--adaptive"]
    for bad in ("independent/area/fast", "a/b/adaptive/c", "/area"):
        with pytest.raises(ValueError):
            time_to_error.variant_flags(bad)


def test_adaptive_against_plain_with_repeats_on_the_default_device(aperture_binary, tmp_path):
    scene = os.path.join(ROOT, "scenes", "sampleScene.txt")
    out = str(tmp_path / "tte.json")
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python"))
    r = subprocess.run([sys.executable, "-m", "aperture_tools.experiments.time_to_error", scene,
                        "--reference", str(tmp_path / "ref.exr"), "--reference-spp", "256", "--res", "8x8",
                        "--spp", "4,16", "--target", "0.05", "--repeat", "3", "--variant", "independent/area",
                        "--variant", "independent/area/adaptive", "--aperture", aperture_binary,
                        "--json", out, "--work", str(tmp_path / "work")],
                       capture_output=True, text=True, env=env, timeout=240)
    assert r.returncode == 0, r.stderr
    result = json.load(open(out))
    assert result["repeat"] == 3
    plain, adaptive = result["variants"]
    assert plain["ratio"] == 1.0
    for v in (plain, adaptive):
        assert len(v["times"]) == 3 and len(v["renders"]) == 6
        assert v["time_to_target"] == sorted(v["times"])[1]  # the median of three
        assert len(set(x["rel_mse"] for x in v["renders"])) == 6  # other seeds, other images
    assert adaptive["ratio"] == pytest.approx(adaptive["time_to_target"] / plain["time_to_target"])
    # The adaptive renders say how they split the budget (pilots of 2 and 4 spp).
    assert [x["adaptive"]["pilot_spp"] for x in adaptive["renders"]] == [2, 4] * 3
    assert all("adaptive" not in x for x in plain["renders"])


def test_bad_variant_is_a_usage_error(tmp_path):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python"))
    r = subprocess.run([sys.executable, "-m", "aperture_tools.experiments.time_to_error", "x.txt",
                        "--reference", "r.exr", "--variant", "independent/area/quick"],
                       capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "adaptive" in r.stderr


def test_bad_spp_list_is_a_usage_error(tmp_path):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "python"))
    r = subprocess.run([sys.executable, "-m", "aperture_tools.experiments.time_to_error", "x.txt",
                        "--reference", "r.exr", "--spp", "16,4"], capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "increasing" in r.stderr


def test_the_experiment_runner_runs_it(aperture_binary):
    """`aperture experiment time-to-error` is the same tool, through the binary."""
    r = subprocess.run([aperture_binary, "experiment", "time-to-error", "--help"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "aperture experiment time-to-error" in r.stdout and "--reference" in r.stdout
    listed = subprocess.run([aperture_binary, "experiment", "--help"], capture_output=True,
                            text=True, timeout=60)
    assert "time-to-error" in listed.stdout
