"""Analysis of time to error (time_error.csv, bench/sessions/gpu_session.sh) for the bench report: seconds
to reach a relMSE per variant, interpolated in log-log between the bracketing spp. Returns a list of
fragments (id, title, markdown, charts {name: svg})."""

import math

from .charts import line_chart
from .discovery import _short_device
from .formatting import fmt_ratio, fmt_sig, md_table, median


def _interpolate_time(points, target):
    """points: [(seconds, rel_mse)] by spp; log-log interpolation of seconds at rel_mse=target."""
    for (s0, e0), (s1, e1) in zip(points, points[1:]):
        if (e0 - target) * (e1 - target) <= 0 and e0 != e1:
            t = math.log(target / e0) / math.log(e1 / e0)
            return math.exp(math.log(s0) + t * math.log(s1 / s0))
    return None


def analyse_time_error(run, path, rows, baseline_variant, targets=(1e-2, 1e-3)):
    by_variant = {}
    for r in rows:
        by_variant.setdefault(r["variant"], {}).setdefault(r["spp"], []).append(r)
    summary = []
    series = []
    scatter = {}
    for variant in by_variant:  # file order
        spp_rows = by_variant[variant]
        pts = []
        for spp in sorted(spp_rows):
            rs = spp_rows[spp]
            pts.append((spp, median([r["seconds"] for r in rs]), median([r["rel_mse"] for r in rs]), len(rs)))
        times = [_interpolate_time([(s, e) for _, s, e, _ in pts], t) for t in targets]
        spp_max, s_max, e_max, n_max = pts[-1]
        summary.append({"variant": variant, "points": pts, "times": times,
                        "efficiency": 1.0 / (e_max * s_max), "relmse_spp": e_max * spp_max,
                        "spp_max": spp_max, "seeds": sorted({n for *_, n in pts})})
        series.append((variant, [(s, e) for _, s, e, _ in pts], "5,3" if variant.startswith("wavefront") else None))
        scatter[variant] = [(r["seconds"], r["rel_mse"]) for spp in sorted(spp_rows) for r in spp_rows[spp]]
    base = next((s for s in summary if s["variant"] == baseline_variant), None)
    summary.sort(key=lambda s: (s["times"][-1] is None, s["times"][-1] or 0.0, s["variant"]))
    header = ["variant"] + [f"s to relMSE {t:g}" for t in targets] + \
        [f"time to {targets[-1]:g} vs {baseline_variant}", f"relMSE x spp at {summary[0]['spp_max']} spp",
         "1/(relMSE x s) at the largest spp"]
    table = []
    for s in summary:
        ratio = None
        if base and base["times"][-1] and s["times"][-1]:
            ratio = s["times"][-1] / base["times"][-1]
        table.append([s["variant"]] + [fmt_sig(t, 2) if t else "not reached" for t in s["times"]] +
                     [fmt_ratio(ratio), fmt_sig(s["relmse_spp"], 3), fmt_sig(s["efficiency"], 4)])
    seeds = sorted({n for s in summary for n in s["seeds"]})
    spps = sorted({p[0] for s in summary for p in s["points"]})
    md = md_table(header, table)
    md += (f"\n*Source: `{path}`; {len(rows)} renders, spp {', '.join(map(str, spps))}, "
           f"{'/'.join(map(str, seeds))} seed(s) each. Per variant and spp the median seconds and "
           f"median relMSE over the seeds; seconds to a relMSE interpolated linearly in log-log "
           f"between the bracketing spp; ratios against `{baseline_variant}` from the same file.*\n")
    # Per-spp detail table
    detail_header = ["variant"] + [f"{spp} spp: s / relMSE" for spp in spps]
    detail = []
    for variant in by_variant:
        pts = {p[0]: p for p in next(s for s in summary if s["variant"] == variant)["points"]}
        detail.append([variant] + [f"{fmt_sig(pts[spp][1], 3)} / {fmt_sig(pts[spp][2], 3)}" if spp in pts else "-"
                                   for spp in spps])
    md_detail = md_table(detail_header, detail) + f"\n*Source: `{path}`, medians over seeds.*\n"
    chart_name = f"{run.id}-time_error.svg"
    svg = line_chart(f"relMSE vs render time - {_short_device(run)}, {run.date()[0]}",
                     f"filled: median over seeds per spp; hollow: each render\nsource: {path}",
                     "render time (s, log)", "relMSE (log)", series, scatter=scatter)
    return [("time_error", "Time to error per variant", md, {chart_name: svg}),
            ("time_error_detail", "Time to error, every spp", md_detail, {})]
