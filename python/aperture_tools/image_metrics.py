"""Error metrics and the per-pixel Welch test, in numpy and scipy (the Student t tail), with
the same definitions as the C++ validation library (validation/image_metrics.h, validation/image_compare.h): every metric is
per pixel-channel in linear radiance, non-finite values are excluded and counted."""
import math

import numpy as np

REL_MSE_EPSILON = 0.01     # relMSE = mean (x - r)^2 / (r^2 + eps)
PERCENTAGE_EPSILON = 0.01  # SMAPE = mean |x - r| / (|x| + |r| + eps)

# Per-pixel test options (PixelTestOptions in image_compare.h).
ALPHA = 0.01
PASS_FRACTION = 0.9975
MEAN_Z_LIMIT = 4.0
RELATIVE_FLOOR = 1e-5


def error_metrics(test, reference):
    """Dict with mse, rmse, rel_mse, smape, mape, values (finite pixel-channels) and
    non_finite (pixel-channels where either image is NaN or infinite). test and reference:
    images.Image or arrays of the same shape."""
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
    from scipy import special  # imported here: every other metric needs numpy alone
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


def _conservative_dof(na, nb):
    """min(na - 1, nb - 1) over the sides with more than one sample: Welch-Satterthwaite's dof
    grows where an estimated variance happens to be small, which a few replicas make common (4
    replicas of a Gaussian pixel: 0.4% of pixel-channels below p = 5e-5, 70x too many; with this
    rule at or below the nominal rate), so a replica test takes the smaller side's dof instead."""
    sides = [n - 1.0 for n in (na, nb) if n > 1.0]
    return min(sides) if sides else np.inf


def pixel_test(a, b, alpha=ALPHA, pass_fraction=PASS_FRACTION, mean_z_limit=MEAN_Z_LIMIT,
               relative_floor=RELATIVE_FLOOR, conservative_dof=False):
    """Per-pixel-channel Welch t-test of image a against b (images.Image: rgb, variance or None
    for exact, spp), Sidak-corrected, plus the image-mean z test per channel. Returns a dict:
    tested, passing, pass_fraction, sidak_alpha, p_min, family_p (the Sidak-adjusted smallest
    p-value: the family-wise p-value of 'every pixel-channel agrees'), mean_z (3), passed,
    and the arrays p_values and z_scores. An array for a or b is an exact image."""
    from .images import as_image
    a, b = as_image(a), as_image(b)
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
    if conservative_dof:
        dof = np.where(np.isfinite(dof), _conservative_dof(a.spp, b.spp), dof)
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


NOT_APPLICABLE = "n/a"
EXACT_ATTRIBUTE = "reference:exact"  # "1" on an image that is exact (a closed form), not an estimate


def missing_variance(image, label):
    """Why image (images.Image) cannot take part in a per-pixel test, or None when it can: it
    has a variance layer, or it says it is exact. An image without either is an estimate whose
    error is unknown (a --sampler sobol or stratified render, POV-Ray, one Mitsuba run), and
    treating it as exact would fail the test for its own noise, which no renderer earned."""
    if image.variance is not None:
        return None
    attrs = image.attributes or {}
    if str(attrs.get(EXACT_ATTRIBUTE, "")).lower() in ("1", "true", "yes"):
        return None
    note = str(attrs.get("aperture:variance", ""))
    if note.startswith("omitted"):
        return "%s has no variance layer (%s sampler: %s); run the test across seed replicas" % (
            label, attrs.get("aperture:sampler", "?"), note[len("omitted"):].lstrip(": "))
    return ("%s has no variance layer and does not say it is exact (%s=1): its error is unknown "
            "(POV-Ray, a Mitsuba run without replicas); stack replicas (aperture_tools.references."
            "stack_runs) or run the test across seed replicas" % (label, EXACT_ATTRIBUTE))


def replica_estimate(replicas):
    """One estimate from independent replicas (images.Image of one scene, other seeds): the mean
    of their means, the variance of that mean from their spread, and spp = the replica count
    (Welch's degrees of freedom count replicas); as validation/render_harness.h's
    ReplicaEstimate. Needs >= 2."""
    from .images import Image
    if len(replicas) < 2:
        raise ValueError("a replica estimate needs at least 2 replicas, got %d" % len(replicas))
    stack = np.stack([r.rgb for r in replicas])
    n = len(replicas)
    return Image(stack.mean(axis=0), stack.var(axis=0, ddof=1) / n, spp=n,
                 attributes={"reference:runs": str(n)})


def _pixel_columns(pt, prefix="pixel"):
    return {prefix + "_pass_fraction": pt["pass_fraction"], prefix + "_p_value": pt["family_p"],
            prefix + "_p_min": pt["p_min"], prefix + "_test_passed": pt["passed"],
            "mean_z_max" if prefix == "pixel" else prefix + "_mean_z_max": float(np.max(np.abs(pt["mean_z"])))}


def not_applicable_columns(why, prefix="pixel"):
    cols = _pixel_columns({"pass_fraction": 0, "family_p": 0, "p_min": 0, "passed": 0, "mean_z": [0]}, prefix)
    out = {k: NOT_APPLICABLE for k in cols}
    out[prefix + "_test_note"] = why
    return out


def pixel_test_columns(test, reference, prefix="pixel", replicas=False):
    """The pixel test's columns of test against reference, or n/a (with the reason in
    PREFIX_test_note) where either lacks the variance the test needs. replicas: test is a
    replica_estimate (few degrees of freedom: the conservative rule)."""
    why = missing_variance(test, "the test image") or missing_variance(reference, "the reference")
    if why:
        return not_applicable_columns(why, prefix)
    out = _pixel_columns(pixel_test(test, reference, conservative_dof=replicas), prefix)
    out[prefix + "_test_note"] = ""
    return out


def compare(test, reference, replicas=False):
    """All the numbers of one job: error metrics of test against reference and the pixel test
    (both images.Image). Flat dict of scalars; the pixel test's are "n/a" where an image lacks
    the variance it needs (pixel_test_note says why). replicas: as pixel_test_columns."""
    m = error_metrics(test.rgb, reference.rgb)
    ref_mse, ref_rel_mse = reference_noise(reference.rgb, reference.variance)
    out = {
        "reference_mse": ref_mse, "reference_rel_mse": ref_rel_mse,
        "mse": m["mse"], "rmse": m["rmse"], "rel_mse": m["rel_mse"], "smape": m["smape"],
        "mape": m["mape"], "non_finite": m["non_finite"],
    }
    out.update(pixel_test_columns(test, reference, replicas=replicas))
    return out
