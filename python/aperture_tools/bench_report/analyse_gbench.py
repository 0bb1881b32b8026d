"""Analysis of Google Benchmark JSON for the bench report: one row per benchmark (the median
aggregate, else the median of its repetitions), then the megakernel depth sweep, the material-count
comparison, the wavefront variants against the megakernel, and whatever else as a plain table.
Returns a list of fragments (id, title, markdown, charts {name: svg})."""

import math
import os

from .charts import bar_chart, line_chart
from .discovery import _short_device
from .formatting import fmt_pct, fmt_ratio, fmt_si, fmt_sig, md_table, median


SUFFIXES = ("manual_time", "real_time", "process_time")


def _parse_bench_name(run_name):
    parts = run_name.split("/")
    family = parts[0]
    labels, params = [], {}
    for p in parts[1:]:
        if p in SUFFIXES or p.startswith("min_time:") or p.startswith("repeats:") \
                or p.startswith("iterations:"):
            continue
        if ":" in p:
            k, v = p.split(":", 1)
            params[k] = v
        else:
            labels.append(p)
    return family, labels, params


def gbench_rows(parsed):
    """One row per benchmark (run_name): the median aggregate when there is one, else the median
    of its iteration entries; with the number of repetitions it stands for."""
    groups = {}
    order = []
    skipped = 0
    for e in parsed["entries"]:
        if e.get("error_occurred") or e.get("skipped"):
            skipped += 1
            continue
        run_name = e.get("run_name") or e.get("name")
        if run_name not in groups:
            groups[run_name] = {"iterations": [], "median": None}
            order.append(run_name)
        if e.get("run_type") == "aggregate":
            if e.get("aggregate_name") == "median":
                groups[run_name]["median"] = e
        else:
            groups[run_name]["iterations"].append(e)
    rows = []
    for run_name in order:
        g = groups[run_name]
        if g["median"] is not None:
            row = dict(g["median"])
            reps = row.get("repetitions", len(g["iterations"]))
            how = "median aggregate"
        elif g["iterations"]:
            its = g["iterations"]
            row = dict(its[0])
            for key, value in its[0].items():
                if isinstance(value, (int, float)) and not isinstance(value, bool):
                    row[key] = median([i[key] for i in its if isinstance(i.get(key), (int, float))])
            reps = len(its)
            how = "one repetition" if reps == 1 else "median of repetitions"
            declared = its[0].get("repetitions", reps)
            if declared != reps:
                how += f" ({reps} of {declared} before the cut)"
        else:
            continue
        family, labels, params = _parse_bench_name(run_name)
        unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[row.get("time_unit", "ns")]
        row.update({"_family": family, "_labels": labels, "_params": params, "_reps": reps, "_how": how,
                    "_seconds": row.get("real_time", float("nan")) * unit})
        rows.append(row)
    return rows, skipped


def _cut_note(path, parsed):
    if parsed["truncated"]:
        return (f"`{path}` is cut off (no closing `]}}`): {parsed['recovered']} whole entries "
                f"recovered before the cut.")
    return f"`{path}`: complete, {parsed['recovered']} entries."


def _samples_per_iteration(row):
    sps = row.get("samples_per_second")
    if sps is None or not math.isfinite(row["_seconds"]):
        return None
    return sps * row["_seconds"]


def analyse_gbench(run, path, parsed, baseline_kernel):
    rows, skipped = gbench_rows(parsed)
    ctx = parsed["context"]
    head = _cut_note(path, parsed)
    if skipped:
        head += f" {skipped} entries reported an error and were left out."
    head += (f" Context: device {ctx.get('device', 'not recorded')}, driver "
             f"{ctx.get('driver', 'not recorded')}, date {ctx.get('date', 'not recorded')}, "
             f"host {ctx.get('host_name', '?')} ({ctx.get('num_cpus', '?')} CPUs, load average "
             f"{', '.join(fmt_sig(x, 3) for x in ctx.get('load_avg', [])) or '?'}).")
    fragments = []
    mega = [r for r in rows if r["_family"] == "BM_Megakernel"]
    depth_rows = [r for r in mega if "depth" in r["_params"] and len(r["_labels"]) == 2]
    mat_rows = [r for r in mega if "materials" in r["_params"]]
    wave = [r for r in rows if r["_family"] in ("BM_Wavefront", "BM_MegakernelRef")]
    known = set(map(id, depth_rows + mat_rows + wave))
    other = [r for r in rows if id(r) not in known]
    stem = os.path.basename(path).rsplit(".", 1)[0]
    # A file that is a run of its own needs no second name in its ids.
    prefix = "" if stem == run.id else stem + "/"
    stem = prefix.rstrip("/")
    if depth_rows:
        fragments += _depth_sweep(run, path, stem, depth_rows, head, baseline_kernel)
    if mat_rows:
        fragments += _materials(run, path, stem, mat_rows, head, baseline_kernel)
    if wave:
        fragments += _wavefront(run, path, stem, wave, head)
    if other:
        table = [[f"`{r['run_name'] if 'run_name' in r else r['name']}`", r["_reps"],
                  fmt_sig(r["_seconds"] * 1e3, 4), fmt_si(r.get("samples_per_second"))] for r in other]
        md = md_table(["benchmark", "reps", "ms per iteration", "samples/s"], table)
        fragments.append((f"{prefix}other", "Other benchmarks", head + "\n\n" + md, {}))
    if not rows:
        fragments.append((f"{prefix}empty", "Google Benchmark", head + " No whole benchmark entries.\n", {}))
    return fragments


def _pre(stem, sep="/"):
    return stem + sep if stem else ""


def _spi_text(rows):
    spis = sorted({round(_samples_per_iteration(r) or 0) for r in rows})
    return f"{fmt_si(spis[0])} samples per iteration" if len(spis) == 1 and spis[0] else "samples per iteration vary"


def _spi_note(rows):
    spis = sorted({round(_samples_per_iteration(r) or 0) for r in rows})
    if len(spis) == 1 and spis[0]:
        return (f" Every row: {fmt_si(spis[0])} samples per iteration (samples_per_second x "
                f"time per iteration) and {fmt_sig(min(r['_seconds'] for r in rows) * 1e3, 3)}-"
                f"{fmt_sig(max(r['_seconds'] for r in rows) * 1e3, 3)} ms per iteration.")
    return ""


def _depth_sweep(run, path, stem, rows, head, baseline_kernel):
    kernels = []
    scenes = []
    cell = {}
    reps = set()
    for r in rows:
        kernel, scene = r["_labels"]
        depth = int(r["_params"]["depth"])
        if kernel not in kernels:
            kernels.append(kernel)
        if scene not in scenes:
            scenes.append(scene)
        cell[(scene, depth, kernel)] = r
        reps.add(r["_how"] if r["_reps"] == 1 else f"{r['_how']} of {r['_reps']}")
    depths = sorted({d for _, d, _ in cell})
    others = [k for k in kernels if k != baseline_kernel]
    header = ["scene", "depth"] + [f"{k} samples/s" for k in kernels] + \
        [f"{k} / {baseline_kernel}" for k in others] + ["rays/sample"]
    table = []
    for scene in scenes:
        for depth in depths:
            present = [k for k in kernels if (scene, depth, k) in cell]
            if not present:
                continue
            base = cell.get((scene, depth, baseline_kernel))
            line = [scene, depth]
            line += [fmt_si(cell[(scene, depth, k)]["samples_per_second"]) if k in present else "-" for k in kernels]
            for k in others:
                if base and k in present:
                    line.append(fmt_ratio(cell[(scene, depth, k)]["samples_per_second"] / base["samples_per_second"]))
                else:
                    line.append("-")
            rps = cell[(scene, depth, present[0])].get("rays_per_sample")
            line.append(fmt_sig(rps, 3) if rps is not None else "n/a")
            table.append(line)
    md = head + _spi_note(rows) + f" Rows: {'; '.join(sorted(reps))}.\n\n" + md_table(header, table)
    md += (f"\n*Source: `{path}`, Google Benchmark manual time (the render's own seconds). "
           f"Ratios: samples/s over the `{baseline_kernel}` row with the same scene and depth "
           f"in this file.*\n")
    series = []
    for scene in scenes:
        for k in kernels:
            pts = [(d, cell[(scene, d, k)]["samples_per_second"]) for d in depths if (scene, d, k) in cell]
            if pts:
                series.append((f"{k}, {scene}", pts, "5,3" if "open" in scene else None))
    chart = f"{run.id}-{_pre(stem, '-')}depth.svg"
    svg = line_chart(f"Samples/s vs max depth - {_short_device(run)}, {run.date()[0]}",
                     f"Google Benchmark, manual time, {_spi_text(rows)}\nsource: {path}",
                     "max depth (scattering events, log2)", "samples per second (log)", series,
                     xlog=True, ylog=True, xbase=2, xticks_at=depths)
    return [(f"{_pre(stem)}depth", "Megakernel: depth sweep, closed vs open", md, {chart: svg})]


def _materials(run, path, stem, rows, head, baseline_kernel):
    kernels, counts, cell = [], [], {}
    for r in rows:
        kernel = r["_labels"][0]
        n = int(r["_params"]["materials"])
        kernels += [kernel] if kernel not in kernels else []
        counts += [n] if n not in counts else []
        cell[(kernel, n)] = r
    counts.sort()
    header = ["kernel"] + [f"{n} materials" for n in counts] + [f"{counts[-1]} vs {counts[0]}"]
    table = []
    groups = []
    for k in kernels:
        line = [k]
        for n in counts:
            line.append(fmt_si(cell[(k, n)]["samples_per_second"]) if (k, n) in cell else "-")
        lo, hi = cell.get((k, counts[0])), cell.get((k, counts[-1]))
        line.append(fmt_ratio(hi["samples_per_second"] / lo["samples_per_second"]) if lo and hi else "-")
        table.append(line)
    for n in counts:
        groups.append((f"{n} materials", {k: (cell[(k, n)]["samples_per_second"], None, None)
                                          for k in kernels if (k, n) in cell}))
    md = head + _spi_note(rows) + "\n\n" + md_table(header, table)
    md += f"\n*Source: `{path}`. Ratio: samples/s with the most materials over the fewest, same kernel, this file.*\n"
    chart = f"{run.id}-{_pre(stem, '-')}materials.svg"
    svg = bar_chart(f"Samples/s vs material count - {_short_device(run)}, {run.date()[0]}",
                    f"{_spi_text(rows)}\nsource: {path}", "samples per second", groups, kernels,
                    xlabel="material table size")
    return [(f"{_pre(stem)}materials", "Megakernel: few vs many materials", md, {chart: svg})]


def _wavefront(run, path, stem, rows, head):
    ref = {}
    variants = []
    cases = []
    cell = {}
    for r in rows:
        if r["_family"] == "BM_MegakernelRef":
            variant, scene = "megakernel", r["_labels"][0]
        else:
            variant, scene = r["_labels"][0], r["_labels"][1]
        depth = int(r["_params"].get("depth", 0))
        case = (scene, depth)
        if case not in cases:
            cases.append(case)
        if variant not in variants:
            variants.append(variant)
        cell[(case, variant)] = r
        if variant == "megakernel":
            ref[case] = r
    table = []
    groups = []
    wave_variants = [v for v in variants if v != "megakernel"]
    for case in cases:
        base = ref.get(case)
        bars = {}
        for v in variants:
            r = cell.get((case, v))
            if r is None:
                continue
            wall = r.get("wall_seconds", r["_seconds"])
            ratio = wall / base.get("wall_seconds", base["_seconds"]) if base else None
            share = r.get("compaction_share")
            table.append([case[0], case[1], v, r["_reps"], fmt_sig(wall * 1e3, 4),
                          fmt_sig(r["_seconds"] * 1e3, 4), fmt_si(r.get("wall_samples_per_second", r.get("samples_per_second"))),
                          fmt_ratio(ratio) if v != "megakernel" else "1.00x (baseline)",
                          fmt_pct(share) if share is not None else "-"])
            if v != "megakernel" and ratio is not None:
                bars[v] = (ratio, None, None)
        if bars:
            groups.append((f"{case[0]}\ndepth {case[1]}", bars))
    header = ["scene", "depth", "variant", "reps", "wall ms", "manual ms (GPU for wavefront)",
              "samples/s (wall)", "wall time vs megakernel", "compaction share of GPU time"]
    md = head + _spi_note(rows) + "\n\n" + md_table(header, table)
    md += (f"\n*Source: `{path}`; median of the repetitions. \"wall ms\" is the `wall_seconds` "
           f"counter (RenderStats::seconds for both integrators), the ratio is wall time over the "
           f"megakernel's (`BM_MegakernelRef`, the specialized kernel) for the same scene and depth "
           f"in this file: above 1 the wavefront is slower.*\n")
    charts = {}
    if groups:
        chart = f"{run.id}-{_pre(stem, '-')}wavefront.svg"
        charts[chart] = bar_chart(f"Wavefront vs megakernel, wall time - {_short_device(run)}, {run.date()[0]}",
                                  f"relative to the megakernel, same scene (lower is faster), {_spi_text(rows)}\nsource: {path}",
                                  "wall time / megakernel wall time", groups, wave_variants,
                                  ref=(1.0, "megakernel = 1"), xlabel="scene, max depth",
                                  value_fmt=lambda v: f"{v:.2f}x")
    return [(f"{_pre(stem)}wavefront", "Wavefront compaction variants vs the megakernel", md, charts)]
