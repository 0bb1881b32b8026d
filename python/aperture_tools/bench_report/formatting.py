"""Errors and number/table formatting shared by the parsers, analyses and charts of
the bench report. Every number in the report and the charts goes through these, so the same input
gives the same bytes."""

import math
import os
import re
import statistics


class InputError(Exception):
    """Bad input; the message starts with FILE or FILE:LINE."""


def fmt_si(value, digits=4):
    """2387490802 -> '2.387 G' (4 significant digits, SI prefix)."""
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "n/a"
    if value == 0:
        return "0"
    prefixes = [(1e12, "T"), (1e9, "G"), (1e6, "M"), (1e3, "k"), (1, "")]
    for scale, prefix in prefixes:
        if abs(value) >= scale:
            break
    else:
        scale, prefix = 1, ""
    scaled = value / scale
    decimals = max(0, digits - 1 - int(math.floor(math.log10(abs(scaled)))))
    text = f"{scaled:.{decimals}f}"
    return f"{text} {prefix}".rstrip()


def fmt_sig(value, digits=3):
    """A plain number with `digits` significant digits, no exponent for 1e-4..1e6."""
    if value is None or not math.isfinite(value):
        return "n/a"
    if value == 0:
        return "0"
    magnitude = int(math.floor(math.log10(abs(value))))
    if magnitude < -4 or magnitude >= 6:
        return f"{value:.{digits - 1}e}"
    decimals = max(0, digits - 1 - magnitude)
    return f"{value:.{decimals}f}"


def fmt_ratio(value):
    return "n/a" if value is None else f"{value:.2f}x"


def fmt_pct(value):
    return "n/a" if value is None else f"{100.0 * value:.1f}%"


def median(values):
    return statistics.median(values) if values else None


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join(" --- " for _ in header) + "|"]
    for row in rows:
        out.append("| " + " | ".join(str(c) for c in row) + " |")
    return "\n".join(out) + "\n"


def display_path(path):
    """The path relative to the working directory when it lies below it (stable output)."""
    absolute = os.path.abspath(path)
    cwd = os.getcwd()
    if absolute == cwd or absolute.startswith(cwd + os.sep):
        return os.path.relpath(absolute, cwd).replace(os.sep, "/")
    return absolute.replace(os.sep, "/")


DATE_RE = re.compile(r"(\d{4}-\d{2}-\d{2})")
