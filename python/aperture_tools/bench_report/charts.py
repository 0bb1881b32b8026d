"""The two chart layouts of the bench report, drawn with matplotlib (Agg) and returned as SVG text:
a line chart (log-log by default, optionally with unjoined scatter points) and a grouped bar
chart (optional whiskers and a dashed reference line). Text stays text in the SVG
(svg.fonttype none) and the output is byte-stable: no date, a fixed hash salt for the ids."""

import io
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402

from .formatting import fmt_si, fmt_sig  # noqa: E402

# Colour-blind-safe (Okabe-Ito) colours and distinct markers, so series differ in print too.
PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000",
           "#F0E442", "#999999"]
MARKERS = ["o", "s", "^", "D"]
SIZE_INCHES = (8.2, 4.8)  # 820 x 480 SVG pixels

STYLE = {
    "svg.fonttype": "none",
    "svg.hashsalt": "aperture-bench-report",
    "font.family": "DejaVu Sans",
    "font.size": 9,
    "axes.titlesize": 8.5,
    "axes.edgecolor": "#222",
    "axes.grid": True,
    "grid.color": "#dddddd",
    "grid.linewidth": 0.7,
    "legend.fontsize": 8.5,
    "legend.frameon": False,
}


def tick_label(v):
    """Axis numbers in the report's own notation: 2.5G, 500M, 0.01, 1e-3."""
    if v == 0:
        return "0"
    if abs(v) >= 1000:
        number, _, prefix = fmt_si(v, 3).partition(" ")
        if "." in number:
            number = number.rstrip("0").rstrip(".")
        return number + prefix
    if abs(v) < 0.01:
        return f"{v:.0e}".replace("e-0", "e-")
    text = fmt_sig(v, 3)
    return text.rstrip("0").rstrip(".") if "." in text else text


def _dashes(svg_dash):
    """An SVG dash array ("5,3") as a matplotlib line style."""
    if not svg_dash:
        return "-"
    return (0, tuple(float(v) for v in svg_dash.split(",")))


def _figure(title, subtitle):
    fig, ax = plt.subplots(figsize=SIZE_INCHES, dpi=100, layout="constrained")
    fig.suptitle(title, fontsize=11.5, fontweight="bold")
    ax.set_title(subtitle or "", color="#555", loc="center")
    ax.set_axisbelow(True)
    return fig, ax


def _log_axis(axis, base=10, span_decades=None):
    """Decades labelled; 2 and 5 between them too when the axis spans at most 4 decades."""
    formatter = ticker.FuncFormatter(lambda v, _: tick_label(v))
    axis.set_major_locator(ticker.LogLocator(base=base))
    axis.set_major_formatter(formatter)
    if base == 10:
        axis.set_minor_locator(ticker.LogLocator(base=10, subs=(2.0, 5.0)))
        if span_decades is not None and span_decades <= 4:
            axis.set_minor_formatter(formatter)
        else:
            axis.set_minor_formatter(ticker.NullFormatter())


def _decades(values):
    positive = [v for v in values if v > 0]
    return math.log10(max(positive)) - math.log10(min(positive)) if positive else 0.0


def _svg(fig, title):
    out = io.StringIO()
    with plt.rc_context(STYLE):
        fig.savefig(out, format="svg", metadata={"Date": None, "Title": title})
    plt.close(fig)
    return out.getvalue()


def line_chart(title, subtitle, xlabel, ylabel, series, xlog=True, ylog=True, xbase=10,
               xticks_at=None, scatter=None):
    """series: [(label, [(x, y)], dash)]; scatter: {label: [(x, y)]} extra unjoined points."""
    with plt.rc_context(STYLE):
        fig, ax = _figure(title, subtitle)
        xs, ys = [], []
        for i, (label, pts, dash) in enumerate(series):
            color, marker = PALETTE[i % len(PALETTE)], MARKERS[i % len(MARKERS)]
            extra = (scatter or {}).get(label, [])
            if extra:
                ax.plot([p[0] for p in extra], [p[1] for p in extra], linestyle="none", marker=marker,
                        markersize=4, markerfacecolor="white", markeredgecolor=color, markeredgewidth=0.9)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], color=color, linestyle=_dashes(dash),
                    linewidth=1.6, marker=marker, markersize=5, label=label)
            xs += [p[0] for p in pts + extra]
            ys += [p[1] for p in pts + extra]
        if xlog:
            ax.set_xscale("log", base=xbase)
            _log_axis(ax.xaxis, xbase, _decades(xs))
        if ylog:
            ax.set_yscale("log")
            _log_axis(ax.yaxis, 10, _decades(ys))
        else:
            ax.set_ylim(bottom=min(0.0, min(ys)))
            ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: tick_label(v)))
        if xticks_at:
            ax.set_xticks(list(xticks_at), [tick_label(v) for v in xticks_at])
            ax.xaxis.set_minor_locator(ticker.NullLocator())
        ax.grid(True, which="minor", color="#f0f0f0", linewidth=0.5)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
        return _svg(fig, title)


def bar_chart(title, subtitle, ylabel, groups, series_names, ylog=False, ref=None, xlabel="",
              value_fmt=fmt_si, legend=True):
    """groups: [(group label, {series name: (value, lo, hi)})]; lo/hi may be None."""
    with plt.rc_context(STYLE):
        fig, ax = _figure(title, subtitle)
        n_series = len(series_names)
        width = min(0.8 / max(1, n_series), 0.45)
        label_values = n_series * len(groups) <= 24
        top = 0.0
        for s_index, name in enumerate(series_names):
            color = PALETTE[s_index % len(PALETTE)]
            xs, values, lows, highs = [], [], [], []
            for g, (_, data) in enumerate(groups):
                if name not in data:
                    continue
                value, lo, hi = data[name]
                xs.append(g + (s_index - (n_series - 1) / 2) * width)
                values.append(value)
                lows.append(value - lo if lo is not None else 0.0)
                highs.append(hi - value if hi is not None else 0.0)
            if not xs:
                continue
            whiskers = [lows, highs] if any(lows) or any(highs) else None
            ax.bar(xs, values, width * 0.92, color=color, label=name, yerr=whiskers, capsize=4,
                   error_kw={"elinewidth": 1.0, "ecolor": "#222"})
            for x, value, high in zip(xs, values, highs):
                top = max(top, value + high)
                if label_values:  # above the whisker, not under it
                    ax.annotate(value_fmt(value), (x, value + high), xytext=(0, 2), textcoords="offset points",
                                ha="center", va="bottom", fontsize=7.5)
        if ref is not None:
            ax.axhline(ref[0], color="#444", linewidth=1.2, linestyle=(0, (5, 4)), label=ref[1])
        labels = [g[0] for g in groups]
        ax.set_xticks(range(len(groups)), labels)
        if len(groups) > 6 or max((len(s) for label in labels for s in label.split("\n")), default=0) * len(groups) > 90:
            plt.setp(ax.get_xticklabels(), rotation=30, ha="right", rotation_mode="anchor")
        ax.tick_params(axis="x", length=0)
        ax.grid(False, axis="x")
        # At least three groups' room, so that one group of bars is not stretched over the axes.
        spare = max(0.0, 3.0 - len(groups)) / 2
        ax.set_xlim(-0.6 - spare, len(groups) - 0.4 + spare)
        if ylog:
            ax.set_yscale("log")
            _log_axis(ax.yaxis, 10, None)
        else:
            ax.set_ylim(0.0, max(top, ref[0] if ref else 0.0) * 1.1)
            ax.yaxis.set_major_formatter(ticker.FuncFormatter(lambda v, _: tick_label(v)))
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if legend:
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
        return _svg(fig, title)
