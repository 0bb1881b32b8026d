"""Analyses of jsonl records for the bench report: render stats (throughput.jsonl, `aperture render
--stats`) and mesh-scale records (bench/mesh_bench.cpp). Each analysis returns a list of fragments
(id, title, markdown, charts {name: svg})."""

import os

from .charts import bar_chart
from .discovery import _short_device
from .formatting import fmt_ratio, fmt_si, fmt_sig, md_table, median


def _kernel_label(r):
    """The kernel build plus what else picks the pipeline, when the stats record it: a geometry
    placement other than storage ("+uniform", "+shared") and path regeneration ("+regen")."""
    label = r.get("kernel_features")
    if label is None:
        return None
    if r.get("geometry") not in (None, "storage"):
        label += " +" + r["geometry"]
    if r.get("regenerate_paths") is True:
        label += " +regen"
    return label


def _render_group_key(r):
    return (r.get("scene", "?"), f"{r.get('width', '?')}x{r.get('height', '?')}",
            r.get("max_depth", "?"), r.get("integrator", "path"), _kernel_label(r), r.get("spp", "?"))


def analyse_render(run, path, records, baseline_kernel):
    groups = {}
    for r in records:
        groups.setdefault(_render_group_key(r), []).append(r)
    rows = []
    chart_groups = []
    # Baseline per (scene, res, depth, integrator, spp): the kernel whose features start with
    # the named baseline, in this file only.
    base_sps = {}
    for key, rs in groups.items():
        features = key[4] or ""
        if features.split(" ")[0] == baseline_kernel and "+" not in features:
            base_sps[key[:4] + key[5:]] = median([r["samples_per_second"] for r in rs])
    order = sorted(groups, key=lambda k: (str(k[0]), str(k[1]), str(k[2]), str(k[3]), str(k[5]),
                                          median([r["samples_per_second"] for r in groups[k]])))
    scenes = {k[0] for k in order}
    spps = {k[5] for k in order}
    for key in order:
        rs = groups[key]
        sps = [r["samples_per_second"] for r in rs]
        med = median(sps)
        base = base_sps.get(key[:4] + key[5:])
        ratio = med / base if base else None
        kernel = key[4] if key[4] is not None else "(not recorded)"
        seconds = median([r["seconds"] for r in rs if "seconds" in r]) if all("seconds" in r for r in rs) else None
        rays = median([r["rays_per_sample"] for r in rs]) if all("rays_per_sample" in r for r in rs) else None
        rows.append([f"`{key[0]}`", key[1], key[2], kernel, key[5], len(rs), fmt_sig(seconds, 4) if seconds else "n/a",
                     f"**{fmt_si(med)}**", f"{fmt_si(min(sps))} - {fmt_si(max(sps))}",
                     fmt_sig(rays, 4) if rays else "n/a", fmt_ratio(ratio)])
        label = kernel
        if len(scenes) > 1:
            label = os.path.basename(str(key[0])).replace(".txt", "") + "\n" + label
        if len(spps) > 1:
            label += f"\n{key[5]} spp"
        chart_groups.append((label, {"samples/s": (med, min(sps), max(sps))}))
    header = ["scene", "res", "depth", "kernel", "spp", "runs", "s per run (median)",
              "samples/s (median)", "min - max", "rays/sample", f"vs {baseline_kernel}"]
    md = md_table(header, rows)
    md += (f"\n*Source: `{path}` ({len(records)} renders). samples/s = samples / `seconds` of "
           f"`aperture render --stats` (set-up and compilation excluded). Ratio: median samples/s "
           f"over the median of the `{baseline_kernel}` kernel's runs with the same scene, "
           f"resolution, depth and spp in this file.*\n")
    chart_name = f"{run.id}-throughput.svg"
    first = records[0]
    sub = (f"{first.get('width')}x{first.get('height')}, depth {first.get('max_depth')}, "
           f"median of runs (whiskers: min-max)\nsource: {path}")
    svg = bar_chart(f"Samples/s per kernel - {_short_device(run)}, {run.date()[0]}", sub,
                    "samples per second", chart_groups, ["samples/s"], xlabel="kernel build (--kernel)",
                    legend=False)
    return [("throughput", "Throughput per kernel", md, {chart_name: svg})]


def analyse_mesh(run, path, records):
    rows = []
    for r in sorted(records, key=lambda r: r["triangles"]):
        rows.append([f"{r['triangles']:,}", fmt_sig(r.get("obj_mb", float("nan")), 3),
                     fmt_sig(r.get("load_s", float("nan")), 3), fmt_sig(r.get("build_s", float("nan")), 3),
                     r.get("bvh_depth", "n/a"), fmt_sig(r.get("gpu_mb", float("nan")), 3),
                     fmt_si(r["rays_per_s"]), fmt_si(r.get("sample_rays_per_s")),
                     fmt_ratio(r.get("relative"))])
    res = records[0].get("res")
    spp = records[0].get("spp")
    md = md_table(["triangles", "OBJ MB", "load s", "BVH build s", "BVH depth", "GPU MB",
                   "rays/s", "sample scene rays/s", "vs sample scene"], rows)
    md += (f"\n*Source: `{path}` (bench/mesh_bench.cpp, {res}x{res}, {spp} spp; one run per size). "
           f"\"vs sample scene\" is the file's own `relative` field: rays/s over the sample scene's "
           f"rays/s measured in the same run.*\n")
    return [("mesh", "Mesh scale", md, {})]
