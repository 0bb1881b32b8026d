"""The numbers of the experiment report: the jobs' rows averaged over seeds per (scene,
variant, budget), a variant's convergence curve, and the equal-time and equal-error tables."""
import math

import numpy as np

from .comparison_stats import first_crossing, loglog_interp

METRICS = [("rel_mse", "relMSE"), ("mse", "MSE"), ("smape", "SMAPE")]
MAIN_METRIC = "rel_mse"


def _num(v):
    try:
        f = float(v)
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) else None


def _mean_or_none(values):
    """The mean of the numeric values, None where any is n/a (no per-pixel test possible)."""
    nums = [_num(v) for v in values]
    return None if any(v is None for v in nums) else float(np.mean(nums))


def aggregate(rows):
    """Mean over seeds per (scene, variant, budget_kind, budget): a list of dicts with the
    mean and standard error of each metric, mean spp, mean seconds and the seed count."""
    groups = {}
    for r in rows:
        if r.get("status") != "ok" or _num(r.get(MAIN_METRIC)) is None:
            continue
        groups.setdefault((r["scene"], r["variant"], r["budget_kind"], float(r["budget"])), []).append(r)
    out = []
    for (scene, variant, kind, budget), rs in groups.items():
        g = {"scene": scene, "variant": variant, "budget_kind": kind, "budget": budget, "seeds": len(rs),
             "spp": float(np.mean([float(r["spp"]) for r in rs])),
             "seconds": float(np.mean([float(r["seconds"]) for r in rs])),
             "pass_fraction": _mean_or_none([r["pixel_pass_fraction"] for r in rs]),
             "passed": sum(1 for r in rs if r["pixel_test_passed"] in (True, "True", "true")),
             "pixel_note": next((r.get("pixel_test_note") for r in rs if r.get("pixel_test_note")), ""),
             "replica": {k: rs[0].get("replica_pixel_" + k) for k in ("pass_fraction", "test_passed", "test_note")},
             "replicas": rs[0].get("replicas"),
             "non_finite": sum(int(r["nonfinite_samples"] or 0) for r in rs)}
        for m, _ in METRICS:
            vals = np.array([float(r[m]) for r in rs])
            g[m] = float(vals.mean())
            g[m + "_se"] = float(vals.std(ddof=1) / math.sqrt(len(vals))) if len(vals) > 1 else 0.0
        for m in ("reference_mse", "reference_rel_mse"):
            vals = [v for v in (_num(r.get(m)) for r in rs) if v is not None]
            g[m] = float(np.mean(vals)) if vals else None
        out.append(g)
    out.sort(key=lambda g: (g["scene"], g["variant"], g["budget_kind"], g["budget"]))
    return out


def series(agg, scene, variant, x, metric, kinds=("spp", "seconds")):
    """Sorted (x, y, yerr) arrays of one variant's curve; x is 'spp' or 'seconds'."""
    pts = [g for g in agg if g["scene"] == scene and g["variant"] == variant and g["budget_kind"] in kinds
           and g[metric] > 0 and g[x] > 0]
    pts.sort(key=lambda g: g[x])
    return (np.array([g[x] for g in pts]), np.array([g[metric] for g in pts]),
            np.array([g.get(metric + "_se", 0.0) for g in pts]))


def equal_time_table(agg, scene, variants, baseline, metric=MAIN_METRIC, time_budgets=()):
    """Rows of (seconds, {variant: (error, spp or None)}, source). From time-budget jobs where
    there are any; otherwise log-log interpolated on every job's measured seconds at three
    times inside the range all variants cover."""
    rows = []
    if time_budgets:
        for t in time_budgets:
            cells = {}
            for v in variants:
                g = [a for a in agg if a["scene"] == scene and a["variant"] == v and a["budget_kind"] == "seconds"
                     and a["budget"] == float(t)]
                cells[v] = (g[0][metric], g[0]["spp"]) if g else (None, None)
            rows.append((float(t), cells, "time budget"))
        return rows
    curves = {v: series(agg, scene, v, "seconds", metric) for v in variants}
    if any(len(c[0]) == 0 for c in curves.values()):
        return rows
    lo = max(c[0][0] for c in curves.values())
    hi = min(c[0][-1] for c in curves.values())
    if lo > hi:
        return rows
    times = [lo] if hi <= lo * 1.0001 else list(np.geomspace(lo, hi, 3))
    for t in times:
        cells = {}
        for v, (xs, ys, _) in curves.items():
            e = loglog_interp(xs, ys, t)
            sxs, sys_, _ = series(agg, scene, v, "seconds", "spp")
            cells[v] = (e, loglog_interp(sxs, sys_, t) if len(sxs) else None)
        rows.append((float(t), cells, "interpolated"))
    return rows


def equal_error_table(agg, scene, variants, baseline, metric=MAIN_METRIC):
    """Rows of (target error, {variant: (seconds, spp)}): the targets are the errors the
    baseline reaches at its spp budgets; seconds and spp are first_crossing() results, where
    each variant's curve first reaches the target (None: not inside its measured range)."""
    bx, by, _ = series(agg, scene, baseline, "spp", metric, kinds=("spp",))
    rows = []
    for target in by:
        cells = {}
        for v in variants:
            txs, tys, _ = series(agg, scene, v, "seconds", metric)
            sxs, sys_, _ = series(agg, scene, v, "spp", metric, kinds=("spp",))
            cells[v] = (first_crossing(txs, tys, target), first_crossing(sxs, sys_, target))
        rows.append((float(target), cells))
    return rows
