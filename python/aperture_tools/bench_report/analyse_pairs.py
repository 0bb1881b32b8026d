"""Analysis of interleaved CLI rounds (*pairs*.txt) for the bench report. Returns a list of
fragments (id, title, markdown, charts {name: svg})."""

from .charts import bar_chart
from .formatting import fmt_ratio, fmt_si, md_table, median


def analyse_pairs(run, path, parsed, baseline="mega"):
    comments, rows = parsed
    variants = []
    values = {}
    for r in rows:
        if r["variant"] not in variants:
            variants.append(r["variant"])
        values.setdefault(r["variant"], []).append(r["value"])
    base = median(values[baseline]) if baseline in values else None
    table = []
    bars = {}
    for v in variants:
        med = median(values[v])
        table.append([v, len(values[v]), f"**{fmt_si(med)}**", f"{fmt_si(min(values[v]))} - {fmt_si(max(values[v]))}",
                      fmt_ratio(base / med) if base else "n/a"])
        bars[v] = (med, min(values[v]), max(values[v]))
    md = md_table(["variant", "rounds", "samples/s (median)", "min - max", f"time vs {baseline}"], table)
    note = " ".join(comments)
    md += (f"\n*Source: `{path}`" + (f" ({note})" if note else "") +
           f". Time ratio: median samples/s of `{baseline}` over the variant's, same file.*\n")
    chart = f"{run.id}-pairs.svg"
    svg = bar_chart(f"Interleaved CLI rounds - {run.date()[0]}", f"median of rounds (whiskers: min-max)\nsource: {path}",
                    "samples per second", [("", bars)], variants, xlabel="variant")
    return [("pairs", "Interleaved CLI rounds", md, {chart: svg})]
