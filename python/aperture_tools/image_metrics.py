"""Error metrics and the per-pixel Welch test, in numpy and scipy (the Student t tail), with
the same definitions as the C++ validation library (validation/image_metrics.h, validation/image_compare.h): every metric is
per pixel-channel in linear radiance, non-finite values are excluded and counted."""
import math

import numpy as np
from scipy import special

REL_MSE_EPSILON = 0.01     # relMSE = mean (x - r)^2 / (r^2 + eps)
PERCENTAGE_EPSILON = 0.01  # SMAPE = mean |x - r| / (|x| + |r| + eps)

# Per-pixel test options (PixelTestOptions in image_compare.h).
ALPHA = 0.01
PASS_FRACTION = 0.9975
MEAN_Z_LIMIT = 4.0
RELATIVE_FLOOR = 1e-5


def error_metrics(test, reference):
    """Dict with mse, rmse, rel_mse, smape, mape, values (finite pixel-channels) and
    non_finite (pixel-channels where either image is NaN or infinite)."""
    x = np.asarray(test, dtype=np.float64)
    r = np.asarray(reference, dtype=np.float64)
    if x.shape != r.shape:
        raise ValueError("images differ in size: %s vs %s" % (x.shape, r.shape))
    finite = np.isfinite(x) & np.isfinite(r)
    n = int(finite.sum())
    out = {"values": n, "non_finite": int(finite.size - n)}
    if n == 0:
        out.update(mse=float("nan"), rmse=float("nan"), rel_mse=float("nan"), smape=float("nan"),
                   mape=float("nan"))
        return out
    xf, rf = x[finite], r[finite]
    d = xf - rf
    mse = float(np.mean(d * d))
    out.update(mse=mse, rmse=math.sqrt(mse),
               rel_mse=float(np.mean(d * d / (rf * rf + REL_MSE_EPSILON))),
               smape=float(np.mean(np.abs(d) / (np.abs(xf) + np.abs(rf) + PERCENTAGE_EPSILON))),
               mape=float(np.mean(np.abs(d) / (np.abs(rf) + PERCENTAGE_EPSILON))))
    return out


def reference_noise(reference_rgb, reference_variance):
    """The MSE and relMSE a reference's own noise adds to every measurement against it, in
    expectation: for a test image x independent of the reference r, E (x - r)^2 = Var x + Var r
    + bias^2, so an exact, noise-free render would still measure mean Var r (and relMSE mean
    Var r / (r^2 + eps), with the noisy r in the denominator, as rel_mse has it). The variance
    is that of the reference's mean (the EXR's variance layer). Over the pixel-channels where
    both are finite; (nan, nan) without a variance layer."""
    if reference_variance is None:
        return float("nan"), float("nan")
    r = np.asarray(reference_rgb, dtype=np.float64)
    v = np.asarray(reference_variance, dtype=np.float64)
    finite = np.isfinite(r) & np.isfinite(v)
    if not finite.any():
        return float("nan"), float("nan")
    rf, vf = r[finite], v[finite]
    return float(np.mean(vf)), float(np.mean(vf / (rf * rf + REL_MSE_EPSILON)))


def per_pixel_rel_se(test, reference):
    """Relative squared error per pixel (mean over channels), for heat maps; NaN where
    non-finite."""
    x = np.asarray(test, dtype=np.float64)
    r = np.asarray(reference, dtype=np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        e = (x - r) ** 2 / (r * r + REL_MSE_EPSILON)
    return np.mean(e, axis=2)


def student_two_sided_p(t, dof):
    """P(|T| >= |t|) for Student's t (normal where dof is infinite or > 1e7, as the C++ does);
    0 for non-finite t. scipy's regularized incomplete beta: I_{nu/(nu+t^2)}(nu/2, 1/2)."""
    t, dof = np.broadcast_arrays(np.asarray(t, np.float64), np.asarray(dof, np.float64))
    p = np.zeros(t.shape)
    finite_t = np.isfinite(t)
    normal = finite_t & (~np.isfinite(dof) | (dof > 1e7))
    p[normal] = special.erfc(np.abs(t[normal]) / math.sqrt(2.0))
    student = finite_t & ~normal
    tt, nu = t[student], dof[student]
    p[student] = special.betainc(0.5 * nu, 0.5, nu / (nu + tt * tt))
    return p


def sidak_alpha(alpha, tests):
    return -math.expm1(math.log1p(-alpha) / max(1.0, float(tests)))


def _welch_dof(va, na, vb, nb):
    denom = np.zeros(va.shape)
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        if na > 1.0:
            denom = denom + np.where(va > 0.0, va * va / (na - 1.0), 0.0)
        if nb > 1.0:
            denom = denom + np.where(vb > 0.0, vb * vb / (nb - 1.0), 0.0)
        dof = (va + vb) ** 2 / np.where(denom > 0.0, denom, 1.0)
    infinite = (denom <= 0.0) | ~np.isfinite(denom)
    if na <= 1.0:
        infinite |= va > 0.0
    if nb <= 1.0:
        infinite |= vb > 0.0
    return np.where(infinite, np.inf, dof)


def pixel_test(a, b, alpha=ALPHA, pass_fraction=PASS_FRACTION, mean_z_limit=MEAN_Z_LIMIT,
               relative_floor=RELATIVE_FLOOR):
    """Per-pixel-channel Welch t-test of image a against b (exr.Image: rgb, variance or None
    for exact, spp), Sidak-corrected, plus the image-mean z test per channel. Returns a dict:
    tested, passing, pass_fraction, sidak_alpha, p_min, family_p (the Sidak-adjusted smallest
    p-value: the family-wise p-value of 'every pixel-channel agrees'), mean_z (3), passed,
    and the arrays p_values and z_scores."""
    ma, mb = a.rgb, b.rgb
    if ma.shape != mb.shape:
        raise ValueError("images differ in size: %s vs %s" % (ma.shape, mb.shape))
    va = a.variance if a.variance is not None else np.zeros_like(ma)
    vb = b.variance if b.variance is not None else np.zeros_like(mb)
    floor = relative_floor * np.maximum(np.maximum(np.abs(ma), np.abs(mb)), 1e-3)
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        sigma = np.sqrt(va + vb + floor * floor)
        t = (ma - mb) / sigma
    dof = _welch_dof(va, a.spp, vb, b.spp)
    p = student_two_sided_p(np.where(np.isfinite(t), t, np.nan), dof)
    p = np.where(np.isfinite(t), p, 0.0)
    tested = int(p.size)
    s_alpha = sidak_alpha(alpha, tested)
    passing = int(np.count_nonzero(p > s_alpha))
    frac = passing / tested if tested else 0.0
    per_channel = tested // 3
    with np.errstate(invalid="ignore", over="ignore"):
        mean_a = ma.reshape(-1, 3).sum(axis=0) / per_channel
        mean_b = mb.reshape(-1, 3).sum(axis=0) / per_channel
        se = np.sqrt((va + vb).reshape(-1, 3).sum(axis=0)) / per_channel
        fl = relative_floor * np.maximum(np.maximum(np.abs(mean_a), np.abs(mean_b)), 1e-3)
        mean_z = (mean_a - mean_b) / np.sqrt(se * se + fl * fl)
    means_ok = bool(np.all(np.abs(mean_z) < mean_z_limit))
    p_min = float(p.min()) if tested else 1.0
    family_p = float(-math.expm1(tested * math.log1p(-p_min))) if p_min < 1.0 else 1.0
    return {
        "tested": tested, "passing": passing, "pass_fraction": frac, "sidak_alpha": s_alpha,
        "p_min": p_min, "family_p": family_p,
        "mean_z": [float(v) for v in mean_z],
        "passed": bool(tested > 0 and frac >= pass_fraction and means_ok),
        "p_values": p, "z_scores": np.where(np.isfinite(t), t, 1e30),
    }


def compare(test, reference):
    """All the numbers of one job: error metrics of test against reference and the pixel test
    (both exr.Image). Flat dict of scalars."""
    m = error_metrics(test.rgb, reference.rgb)
    pt = pixel_test(test, reference)
    ref_mse, ref_rel_mse = reference_noise(reference.rgb, reference.variance)
    return {
        "reference_mse": ref_mse, "reference_rel_mse": ref_rel_mse,
        "mse": m["mse"], "rmse": m["rmse"], "rel_mse": m["rel_mse"], "smape": m["smape"],
        "mape": m["mape"], "non_finite": m["non_finite"],
        "pixel_pass_fraction": pt["pass_fraction"], "pixel_p_value": pt["family_p"],
        "pixel_p_min": pt["p_min"], "pixel_test_passed": pt["passed"],
        "mean_z_max": float(np.max(np.abs(pt["mean_z"]))),
    }
