"""The experiment report's plots (matplotlib, Agg): log-log convergence curves as PNG and SVG,
and the per-pixel relative-error heat maps with their colour scale."""
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import colormaps  # noqa: E402

from .convergence_data import series  # noqa: E402
from .plot_ticks import budget_ticks, readable_log_ticks  # noqa: E402
from .. import image_metrics  # noqa: E402

HEAT_RANGE = (-4.0, 1.0)  # log10 of the per-pixel relative squared error


def convergence_plot(agg, scene, variants, metric, label, x, path_base):
    """One log-log plot of `metric` against x ('spp' or 'seconds'), one line per variant;
    written as path_base.png and path_base.svg. Returns False when there is nothing to plot."""
    fig, ax = plt.subplots(figsize=(5.0, 3.6), dpi=100)
    plotted = False
    xmin, xmax, y_at_min = None, None, None
    budgets = set()
    for i, v in enumerate(variants):
        kinds = ("spp",) if x == "spp" else ("spp", "seconds")
        xs, ys, es = series(agg, scene, v, x, metric, kinds=kinds)
        if len(xs) == 0:
            continue
        plotted = True
        budgets.update(float(v) for v in xs)
        ax.errorbar(xs, ys, yerr=es if np.any(es > 0) else None, marker="o", markersize=4, linewidth=1.5,
                    capsize=2, label=v, color="C%d" % (i % 10))
        if xmin is None or xs[0] < xmin:
            xmin, y_at_min = xs[0], ys[0]
        xmax = xs[-1] if xmax is None else max(xmax, xs[-1])
    if not plotted:
        plt.close(fig)
        return False
    if metric in ("mse", "rel_mse") and xmax > xmin:
        # The Monte Carlo rate: error proportional to 1 / samples (or time).
        ax.plot([xmin, xmax], [y_at_min, y_at_min * xmin / xmax], linestyle="--", color="0.6", linewidth=1,
                label="slope -1")
    floors = [g.get("reference_" + metric) for g in agg if g["scene"] == scene and g["variant"] in variants]
    floors = [f for f in floors if f]
    if metric in ("mse", "rel_mse") and floors:
        # What the reference's own noise adds to every point (image_metrics.reference_noise):
        # an unbiased variant's curve flattens here, a biased one's floor lies above it.
        ax.axhline(float(np.median(floors)), linestyle=":", color="0.3", linewidth=1, label="reference noise")
    ax.set_xscale("log")
    ax.set_yscale("log")
    if x == "spp":
        budget_ticks(ax.xaxis, budgets)
    else:
        readable_log_ticks(ax.xaxis, xmin, xmax)
    ax.set_xlabel("samples per pixel" if x == "spp" else "render seconds")
    ax.set_ylabel(label)
    ax.set_title("%s: %s vs %s" % (scene, label, "spp" if x == "spp" else "time"), fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path_base + ".png", dpi=150)
    fig.savefig(path_base + ".svg")
    plt.close(fig)
    return True


def heat_colorbar(path):
    fig, ax = plt.subplots(figsize=(4.0, 0.9), dpi=100)
    grad = np.linspace(0, 1, 256)[None, :]
    ax.imshow(grad, aspect="auto", cmap="inferno", extent=[HEAT_RANGE[0], HEAT_RANGE[1], 0, 1])
    ax.set_yticks([])
    ax.set_xticks(np.arange(HEAT_RANGE[0], HEAT_RANGE[1] + 1))
    ax.set_xticklabels(["1e%d" % int(v) for v in np.arange(HEAT_RANGE[0], HEAT_RANGE[1] + 1)], fontsize=7)
    ax.set_title("per-pixel relative squared error", fontsize=8)
    fig.subplots_adjust(left=0.04, right=0.96, bottom=0.35, top=0.72)
    fig.savefig(path, dpi=150)
    plt.close(fig)


def heat_map(test_rgb, ref_rgb):
    e = image_metrics.per_pixel_rel_se(test_rgb, ref_rgb)
    with np.errstate(divide="ignore", invalid="ignore"):
        le = np.log10(np.where(np.isfinite(e), np.maximum(e, 1e-30), np.nan))
    t = np.clip((le - HEAT_RANGE[0]) / (HEAT_RANGE[1] - HEAT_RANGE[0]), 0.0, 1.0)
    rgba = colormaps["inferno"](np.nan_to_num(t, nan=1.0))
    rgb = (rgba[:, :, :3] * 255).round().astype(np.uint8)
    rgb[~np.isfinite(e)] = (0, 255, 0)  # non-finite pixels in green
    return rgb
