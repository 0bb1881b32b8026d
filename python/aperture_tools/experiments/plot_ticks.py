"""Tick marks a reader can use on the report's log-log plots: the spp axis marked at the
budgets that ran (4, 16, 64, not only 10^1), the time axis at 1-2-5 steps thinned until their
labels fit, and no labels on minor ticks (matplotlib's defaults overlap there)."""
import math

from matplotlib import ticker

MAX_LABELS = 7  # on a 5-inch axis with 8-point labels such as "0.005"


def _plain(value, _pos=None):
    return "%g" % value


def budget_ticks(axis, budgets, max_labels=MAX_LABELS):
    """Major ticks and labels at the budgets (every k-th when there are too many to fit)."""
    values = sorted({float(b) for b in budgets if b > 0})
    step = max(1, math.ceil(len(values) / max_labels))
    axis.set_major_locator(ticker.FixedLocator(values[::step]))
    axis.set_major_formatter(ticker.FuncFormatter(_plain))
    axis.set_minor_locator(ticker.NullLocator())


def readable_log_ticks(axis, low, high, max_labels=MAX_LABELS):
    """Major ticks at the densest of 1-2-5, 1-3, 1 per decade (then every other decade, ...)
    that puts at most max_labels inside [low, high], labelled plainly; minor ticks unlabelled."""
    if not (low > 0 and high > 0):
        return
    lo, hi = math.floor(math.log10(low)), math.ceil(math.log10(high))
    for subs, every in (((1, 2, 5), 1), ((1, 3), 1), ((1,), 1), ((1,), 2), ((1,), 3), ((1,), 5)):
        ticks = [m * 10.0 ** e for e in range(lo, hi + 1) if (e - lo) % every == 0 for m in subs]
        ticks = [t for t in ticks if low * (1 - 1e-9) <= t <= high * (1 + 1e-9)]
        if len(ticks) <= max_labels:
            break
    if len(ticks) < 2:  # less than one labelled step inside: label the ends
        ticks = sorted({float("%.2g" % low), float("%.2g" % high)})
    axis.set_major_locator(ticker.FixedLocator(ticks))
    axis.set_major_formatter(ticker.FuncFormatter(_plain))
    axis.set_minor_locator(ticker.LogLocator(base=10.0, subs="auto"))
    axis.set_minor_formatter(ticker.NullFormatter())
