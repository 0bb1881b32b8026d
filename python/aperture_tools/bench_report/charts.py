"""The two chart layouts of the bench report, drawn with svg.py: a line chart (log-log by default,
optionally with unjoined scatter points) and a grouped bar chart (optional whiskers and a dashed
reference line)."""

from .formatting import fmt_si
from .svg import MARKERS, PALETTE, Axis, Svg, _tick_label


def _frame(svg, left, top, right, bottom, xaxis, yaxis, xlabel, ylabel, title, subtitle,
           xticks=None):
    svg.text(svg.width / 2, 22, title, size=15, anchor="middle", weight="bold")
    for k, part in enumerate((subtitle or "").split("\n")):
        svg.text(svg.width / 2, 40 + 14 * k, part, size=11, anchor="middle", color="#555")
    for v, label, major in yaxis.ticks():
        y = yaxis(v)
        svg.line(left, y, right, y, color="#ddd" if major else "#f0f0f0")
        if major or True:
            svg.text(left - 6, y + 4, label, size=10, anchor="end", color="#222" if major else "#777")
    if xaxis is not None:
        for v, label, major in (xticks or xaxis.ticks()):
            x = xaxis(v)
            svg.line(x, top, x, bottom, color="#ddd" if major else "#f0f0f0")
            svg.text(x, bottom + 15, label, size=10, anchor="middle", color="#222" if major else "#777")
    svg.line(left, bottom, right, bottom)
    svg.line(left, top, left, bottom)
    svg.text((left + right) / 2, svg.height - 10, xlabel, size=12, anchor="middle")
    svg.text(16, (top + bottom) / 2, ylabel, size=12, anchor="middle", rotate=-90)


def _legend(svg, x, y, entries):
    """entries: [(label, color, marker or None, dash or None)]"""
    for i, (label, color, marker, dash) in enumerate(entries):
        yy = y + i * 18
        svg.line(x, yy, x + 22, yy, color=color, width=2, dash=dash)
        if marker:
            svg.marker(x + 11, yy, marker, color)
        svg.text(x + 28, yy + 4, label, size=11)


def line_chart(title, subtitle, xlabel, ylabel, series, xlog=True, ylog=True, xbase=10,
               xticks_at=None, scatter=None):
    """series: [(label, [(x, y)], dash)]; scatter: {label: [(x, y)]} extra unjoined points."""
    svg = Svg(820, 480)
    left, top, right, bottom = 78, 70, 590, 430
    xs = [p[0] for _, pts, _ in series for p in pts] + [p[0] for pts in (scatter or {}).values() for p in pts]
    ys = [p[1] for _, pts, _ in series for p in pts] + [p[1] for pts in (scatter or {}).values() for p in pts]
    xaxis = Axis(min(xs), max(xs), left, right, log=xlog, base=xbase)
    yaxis = Axis(min(ys), max(ys), bottom, top, log=ylog, zero=not ylog)
    xticks = None
    if xticks_at:
        xticks = [(v, _tick_label(v), True) for v in xticks_at]
    _frame(svg, left, top, right, bottom, xaxis, yaxis, xlabel, ylabel, title, subtitle, xticks)
    legend = []
    for i, (label, pts, dash) in enumerate(series):
        color = PALETTE[i % len(PALETTE)]
        marker = MARKERS[i % len(MARKERS)]
        pix = [(xaxis(x), yaxis(y)) for x, y in pts]
        svg.polyline(pix, color, width=1.8, dash=dash)
        for x, y in (scatter or {}).get(label, []):
            svg.marker(xaxis(x), yaxis(y), marker, color, r=2.5, filled=False)
        for x, y in pix:
            svg.marker(x, y, marker, color)
        legend.append((label, color, marker, dash))
    _legend(svg, right + 20, top + 8, legend)
    return svg.render()


def bar_chart(title, subtitle, ylabel, groups, series_names, ylog=False, ref=None, xlabel="",
              value_fmt=fmt_si, legend=True):
    """groups: [(group label, {series name: (value, lo, hi)})]; lo/hi may be None."""
    svg = Svg(820, 480)
    left, top, right, bottom = 78, 70, 590, 420
    values = [v for _, d in groups for (v, lo, hi) in d.values()]
    values += [hi for _, d in groups for (v, lo, hi) in d.values() if hi is not None]
    if ref is not None:
        values.append(ref[0])
    if ylog:
        yaxis = Axis(min(values), max(values), bottom, top, log=True)
    else:
        yaxis = Axis(0.0, max(values), bottom, top, zero=True)
    _frame(svg, left, top, right, bottom, None, yaxis, xlabel, ylabel, title, subtitle)
    n_groups, n_series = len(groups), len(series_names)
    group_w = (right - left) / n_groups
    bar_w = min(40.0, group_w * 0.8 / max(1, n_series))
    base = yaxis(yaxis.base ** yaxis.lo) if ylog else yaxis(0.0)
    for g, (glabel, data) in enumerate(groups):
        x0 = left + g * group_w + (group_w - bar_w * n_series) / 2
        present = [s for s in series_names if s in data]
        for s_index, name in enumerate(series_names):
            if name not in data:
                continue
            value, lo, hi = data[name]
            color = PALETTE[s_index % len(PALETTE)]
            x = x0 + s_index * bar_w
            y = yaxis(value)
            svg.rect(x + 1, min(y, base), bar_w - 2, abs(base - y), color)
            if lo is not None and hi is not None:
                cx = x + bar_w / 2
                svg.line(cx, yaxis(lo), cx, yaxis(hi), color="#222")
                svg.line(cx - 4, yaxis(lo), cx + 4, yaxis(lo), color="#222")
                svg.line(cx - 4, yaxis(hi), cx + 4, yaxis(hi), color="#222")
            if n_series * n_groups <= 24:
                top_y = min(y, base, yaxis(hi) if hi is not None else base)
                svg.text(x + bar_w / 2, top_y - 4, value_fmt(value), size=9, anchor="middle")
        del present
        for k, part in enumerate(glabel.split("\n")):
            svg.text(left + (g + 0.5) * group_w, bottom + 16 + 13 * k, part, size=11, anchor="middle")
    if ref is not None:
        svg.line(left, yaxis(ref[0]), right, yaxis(ref[0]), color="#444", width=1.2, dash="5,4")
    entries = [(name, PALETTE[i % len(PALETTE)], "square", None) for i, name in enumerate(series_names)]
    if ref is not None:
        entries.append((ref[1], "#444", None, "5,4"))
    if legend:
        _legend(svg, right + 20, top + 8, entries)
    return svg.render()
