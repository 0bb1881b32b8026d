"""image_metrics.py against numpy by hand, known distribution values, the C++ constants and the
C++ aperture-compare."""
import math
import os
import re
import subprocess

import numpy as np
import pytest

from aperture_tools import REPOSITORY_ROOT, image_metrics, images


def test_error_metrics_by_hand():
    rng = np.random.default_rng(1)
    ref = rng.uniform(0.0, 2.0, (5, 7, 3))
    test = ref + rng.normal(0.0, 0.1, ref.shape)
    test[1, 2, 0] = np.nan
    test[3, 3, 2] = np.inf
    m = image_metrics.error_metrics(test, ref)
    keep = np.isfinite(test)
    x, r = test[keep], ref[keep]
    assert m["values"] == x.size == 5 * 7 * 3 - 2
    assert m["non_finite"] == 2
    assert m["mse"] == pytest.approx(np.sum((x - r) ** 2) / x.size, rel=1e-12)
    assert m["rmse"] == pytest.approx(math.sqrt(m["mse"]), rel=1e-12)
    assert m["rel_mse"] == pytest.approx(np.sum((x - r) ** 2 / (r ** 2 + 0.01)) / x.size, rel=1e-12)
    assert m["smape"] == pytest.approx(np.sum(np.abs(x - r) / (np.abs(x) + np.abs(r) + 0.01)) / x.size, rel=1e-12)
    assert m["mape"] == pytest.approx(np.sum(np.abs(x - r) / (np.abs(r) + 0.01)) / x.size, rel=1e-12)


def test_error_metrics_hand_numbers():
    # One pixel: test (1, 2, 0), reference (0, 2, 1).
    m = image_metrics.error_metrics(np.array([[[1.0, 2.0, 0.0]]]), np.array([[[0.0, 2.0, 1.0]]]))
    assert m["mse"] == pytest.approx(2.0 / 3.0)
    assert m["rel_mse"] == pytest.approx((1.0 / 0.01 + 0.0 + 1.0 / 1.01) / 3.0)
    assert m["smape"] == pytest.approx((1.0 / 1.01 + 0.0 + 1.0 / 1.01) / 3.0)
    assert image_metrics.error_metrics(np.ones((2, 2, 3)), np.ones((2, 2, 3)))["mse"] == 0.0
    with pytest.raises(ValueError):
        image_metrics.error_metrics(np.ones((2, 2, 3)), np.ones((2, 3, 3)))


def test_distribution_functions():
    # Student's t critical values: P(|T| >= 2.228139) = 0.05 for 10 dof; 12.7062 for 1 dof.
    assert image_metrics.student_two_sided_p(2.228139, 10.0)[()] == pytest.approx(0.05, rel=1e-5)
    assert image_metrics.student_two_sided_p(12.7062047, 1.0)[()] == pytest.approx(0.05, rel=1e-5)
    assert image_metrics.student_two_sided_p(1.959964, np.inf)[()] == pytest.approx(0.05, rel=1e-5)
    assert image_metrics.student_two_sided_p(0.0, 5.0)[()] == pytest.approx(1.0)
    assert image_metrics.student_two_sided_p(np.inf, 5.0)[()] == 0.0
    # Vectorized over t and dof; past 1e7 dof the normal tail, off by O(1/dof) at the switch.
    p = image_metrics.student_two_sided_p(np.array([[1.0, 2.0], [3.0, np.nan]]), np.array([[4.0, 1e6], [2e7, 3.0]]))
    assert p.shape == (2, 2) and p[1, 1] == 0.0
    # 4 dof in closed form: F(t) = 1/2 + 3/8 x (1 - x^2 / 12) with x = t / sqrt(1 + t^2 / 4).
    x = 1.0 / math.sqrt(1.25)
    assert p[0, 0] == pytest.approx(2.0 * (0.5 - 0.375 * x * (1.0 - x * x / 12.0)), rel=1e-12)
    assert image_metrics.student_two_sided_p(3.0, 1e7)[()] == pytest.approx(
        image_metrics.student_two_sided_p(3.0, 1e7 + 1)[()], rel=1e-5)
    assert image_metrics.sidak_alpha(0.01, 1) == pytest.approx(0.01)
    assert image_metrics.sidak_alpha(0.01, 100) == pytest.approx(1 - 0.99 ** 0.01, rel=1e-12)


def _estimate(rng, truth, spp, sigma2=0.04, bias=0.0):
    mean = truth + bias + rng.normal(0.0, math.sqrt(sigma2 / spp), truth.shape)
    return images.Image(mean, np.full(truth.shape, sigma2 / spp), spp)


def test_pixel_test_accepts_agreement_and_rejects_bias():
    rng = np.random.default_rng(2)
    truth = rng.uniform(0.1, 1.0, (32, 32, 3))
    a, b = _estimate(rng, truth, 64), _estimate(rng, truth, 1024)
    r = image_metrics.pixel_test(a, b)
    assert r["tested"] == 32 * 32 * 3 and r["passed"]
    assert r["pass_fraction"] >= 0.9975 and r["family_p"] > 0.01
    # By hand for one pixel-channel: Welch t and its two-sided p.
    va, vb = 0.04 / 64, 0.04 / 1024
    t = (a.rgb[0, 0, 0] - b.rgb[0, 0, 0]) / math.sqrt(va + vb + (1e-5 * max(a.rgb[0, 0, 0], b.rgb[0, 0, 0])) ** 2)
    dof = (va + vb) ** 2 / (va ** 2 / 63 + vb ** 2 / 1023)
    assert r["z_scores"][0, 0, 0] == pytest.approx(t, rel=1e-9)
    assert r["p_values"][0, 0, 0] == pytest.approx(image_metrics.student_two_sided_p(t, dof)[()], rel=1e-9)
    # A 10% bias of the whole image fails both parts of the test.
    c = _estimate(rng, truth * 1.1, 1024)
    r2 = image_metrics.pixel_test(a, c)
    assert not r2["passed"] and max(abs(z) for z in r2["mean_z"]) > 4.0
    # An exact reference (no variance) works, and an exact mismatch fails.
    exact = images.Image(truth, None, 0)
    assert image_metrics.pixel_test(_estimate(rng, truth, 256), exact)["passed"]
    assert not image_metrics.pixel_test(images.Image(truth + 0.01, None, 0), exact)["passed"]
    # NaN pixels fail their test.
    bad = _estimate(rng, truth, 64)
    bad.rgb[0:4, :, :] = np.nan
    assert image_metrics.pixel_test(bad, b)["passing"] <= r["tested"] - 4 * 32 * 3


def test_python_agrees_with_aperture_compare(aperture_compare_binary, tmp_path):
    """The same two EXRs through the C++ tool and through image_metrics.py give the same numbers."""
    tool = aperture_compare_binary
    rng = np.random.default_rng(3)
    truth = rng.uniform(0.05, 1.5, (16, 12, 3))
    a, b = _estimate(rng, truth, 16), _estimate(rng, truth, 256, bias=0.02)
    pa, pb = str(tmp_path / "a.exr"), str(tmp_path / "b.exr")
    images.write_exr(pa, a.rgb, a.variance, {"aperture:spp": 16})
    images.write_exr(pb, b.rgb, b.variance, {"aperture:spp": 256})
    out = subprocess.run([tool, pa, pb, "--out-dir", str(tmp_path / "cmp")], capture_output=True, text=True).stdout
    # Compare with what was written (float32), as the tool reads it.
    A, B = images.read_exr(pa), images.read_exr(pb)
    m = image_metrics.error_metrics(A.rgb, B.rgb)
    r = image_metrics.pixel_test(A, B)
    assert float(re.search(r"^MSE ([0-9.eE+-]+)", out, re.M).group(1)) == pytest.approx(m["mse"], rel=1e-5)
    assert float(re.search(r"^relMSE\S* ([0-9.eE+-]+)", out, re.M).group(1)) == pytest.approx(m["rel_mse"], rel=1e-5)
    assert float(re.search(r"^SMAPE\S* ([0-9.eE+-]+)", out, re.M).group(1)) == pytest.approx(m["smape"], rel=1e-5)
    passing = re.search(r"(\d+) of (\d+) pixel-channels pass", out)
    assert passing, out
    assert int(passing.group(2)) == r["tested"]
    assert abs(int(passing.group(1)) - r["passing"]) <= 1  # float vs double at the threshold
    assert ("result: PASS" in out) == r["passed"]


def test_constants_are_the_cpp_ones():
    """The Python side and validation/image_metrics.h, image_compare.h define the metrics and the
    pixel test alike: the same epsilons and test options, read from the C++ headers."""
    def read(name):
        with open(os.path.join(REPOSITORY_ROOT, "validation", name)) as f:
            return f.read()
    metrics_h, compare_h = read("image_metrics.h"), read("image_compare.h")

    def constant(text, pattern):
        m = re.search(pattern + r"\s*=\s*([0-9.eE+-]+)", text)
        assert m, pattern
        return float(m.group(1))
    assert image_metrics.REL_MSE_EPSILON == constant(metrics_h, r"kRelMseEpsilon")
    assert image_metrics.PERCENTAGE_EPSILON == constant(metrics_h, r"kPercentageEpsilon")
    assert image_metrics.ALPHA == constant(compare_h, r"double alpha")
    assert image_metrics.PASS_FRACTION == constant(compare_h, r"double passFraction")
    assert image_metrics.MEAN_Z_LIMIT == constant(compare_h, r"double meanZLimit")
    assert image_metrics.RELATIVE_FLOOR == constant(compare_h, r"double relativeFloor")
