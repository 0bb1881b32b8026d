"""The numbers behind a comparison of two variants: log-log interpolation on a convergence
curve, where it first reaches an error, the equal-time and equal-error ratios per seed with an
interval from the spread across seeds, a one-line verdict, and job times too short to measure.

Intervals: each seed gives its own ratio (its baseline curve against its variant curve); the
interval is the Student t interval of the mean log ratio over the seeds, back-transformed, so
it is symmetric in log and a ratio of 2 and of 1/2 are equally far from 1."""
import math

import numpy as np

LEVEL = 0.95
# Below this a job's wall time is dominated by the timer's and the launch's granularity
# (lavapipe starts in about 10 ms), not by the rendering it should measure.
TIMER_NOISE_SECONDS = 0.05


def loglog_interp(xs, ys, x):
    """log-log linear interpolation of y at x inside [xs[0], xs[-1]]; None outside."""
    if len(xs) == 0 or x < xs[0] * (1 - 1e-9) or x > xs[-1] * (1 + 1e-9):
        return None
    if len(xs) == 1:
        return float(ys[0])
    return float(np.exp(np.interp(np.log(x), np.log(xs), np.log(ys))))


def first_crossing(xs, ys, target):
    """(x, exact): the smallest x (log-log interpolated) where the curve first reaches
    y <= target, exact False when the first point is already below it (x is then an upper
    bound); None if it never does inside the measured range."""
    for i in range(len(xs)):
        if ys[i] <= target:
            if i == 0:
                return float(xs[0]), bool(ys[0] == target)
            lx0, lx1 = math.log(xs[i - 1]), math.log(xs[i])
            ly0, ly1 = math.log(ys[i - 1]), math.log(ys[i])
            f = (math.log(target) - ly0) / (ly1 - ly0) if ly1 != ly0 else 1.0
            return float(math.exp(lx0 + f * (lx1 - lx0))), True
    return None


def _positive(v):
    try:
        f = float(v)
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) and f > 0 else None


def seed_curves(rows, scene, variant, x, metric, kinds=("spp", "seconds")):
    """{seed: (xs, ys)} of one variant's finished jobs, sorted by x ('spp' or 'seconds')."""
    by_seed = {}
    for r in rows:
        if (r.get("status") != "ok" or r.get("scene") != scene or r.get("variant") != variant
                or r.get("budget_kind") not in kinds):
            continue
        xv, yv = _positive(r.get(x)), _positive(r.get(metric))
        if xv is not None and yv is not None:
            by_seed.setdefault(str(r.get("seed")), []).append((xv, yv))
    return {s: (np.array([p[0] for p in sorted(pts)]), np.array([p[1] for p in sorted(pts)]))
            for s, pts in by_seed.items()}


def ratio_interval(ratios, level=LEVEL):
    """{ratio, low, high, seeds}: the geometric mean of the per-seed ratios and its t interval
    (low and high None from one seed); None without any ratio."""
    logs = [math.log(r) for r in (_positive(v) for v in ratios) if r is not None]
    if not logs:
        return None
    n, mean = len(logs), float(np.mean(logs))
    if n < 2:
        return {"ratio": math.exp(mean), "low": None, "high": None, "seeds": n}
    from scipy import stats  # the t quantile; only the report needs it
    half = float(stats.t.ppf(0.5 + level / 2.0, n - 1)) * float(np.std(logs, ddof=1)) / math.sqrt(n)
    return {"ratio": math.exp(mean), "low": math.exp(mean - half), "high": math.exp(mean + half),
            "seeds": n}


def equal_time_interval(rows, scene, baseline, variant, seconds, metric, time_budget=False):
    """The baseline's error over the variant's at `seconds`, per seed: at that time budget's
    jobs (time_budget), else log-log interpolated on each seed's curve against seconds."""
    def error_at(v):
        if time_budget:
            return {str(r.get("seed")): _positive(r.get(metric)) for r in rows
                    if r.get("status") == "ok" and r.get("scene") == scene and r.get("variant") == v
                    and r.get("budget_kind") == "seconds" and float(r.get("budget")) == float(seconds)}
        return {s: loglog_interp(xs, ys, seconds)
                for s, (xs, ys) in seed_curves(rows, scene, v, "seconds", metric).items()}
    base, var = error_at(baseline), error_at(variant)
    return ratio_interval([base[s] / var[s] for s in base
                           if s in var and base[s] is not None and var[s] is not None])


def equal_error_interval(rows, scene, baseline, variant, target, metric):
    """The baseline's time over the variant's to first reach `target`, per seed (seeds where
    either curve only bounds it, or never gets there, are left out)."""
    def time_to(v):
        out = {}
        for s, (xs, ys) in seed_curves(rows, scene, v, "seconds", metric).items():
            c = first_crossing(xs, ys, target)
            if c is not None and c[1]:
                out[s] = c[0]
        return out
    base, var = time_to(baseline), time_to(variant)
    return ratio_interval([base[s] / var[s] for s in base if s in var])


def format_interval(iv):
    """'1.33x (1.21-1.46x)' or '1.33x (one seed: no interval)'; '&ndash;'-free plain text."""
    if iv is None:
        return "n/a"
    if iv["low"] is None:
        return "%.2fx (one seed: no interval)" % iv["ratio"]
    return "%.2fx (%.2f-%.2fx)" % (iv["ratio"], iv["low"], iv["high"])


def verdict(variant, baseline, equal_time, equal_error, noisy_jobs=0, level=LEVEL):
    """One line on variant against baseline from the equal-time ratio (error of the baseline
    over the variant's at the longest common time) and the equal-error speed-up (at the
    smallest error both reach); either may be None."""
    primary = equal_time or equal_error
    what = "lower error at equal time" if equal_time else "less time to equal error"
    if primary is None:
        line = "%s vs %s: no verdict: their curves share no time range and no error level" % (
            variant, baseline)
    elif primary["low"] is None:
        line = "%s vs %s: %.2fx %s from one seed; no interval, so no verdict (add seeds)" % (
            variant, baseline, primary["ratio"], what)
    else:
        span = "%d%% interval %.2f-%.2fx over %d seeds" % (
            round(level * 100), primary["low"], primary["high"], primary["seeds"])
        if primary["low"] > 1.0:
            line = "%s beats %s: %.2fx %s (%s)" % (variant, baseline, primary["ratio"], what, span)
        elif primary["high"] < 1.0:
            line = "%s loses to %s: %.2fx %s (%s)" % (variant, baseline, primary["ratio"], what, span)
        else:
            line = "%s and %s are not told apart: %.2fx %s (%s spans 1)" % (
                variant, baseline, primary["ratio"], what, span)
        if equal_time and equal_error:
            line += "; equal-error speed-up %s" % format_interval(equal_error)
    if noisy_jobs:
        line += "; %d job(s) under %g s: their times are timer noise" % (noisy_jobs,
                                                                          TIMER_NOISE_SECONDS)
    return line


def timer_noise_jobs(rows, scene=None):
    """The finished jobs (of scene, or all) whose render time is below TIMER_NOISE_SECONDS."""
    out = []
    for r in rows:
        s = _positive(r.get("seconds"))
        if (r.get("status") == "ok" and (scene is None or r.get("scene") == scene)
                and s is not None and s < TIMER_NOISE_SECONDS):
            out.append(r)
    return out
