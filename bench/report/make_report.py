#!/usr/bin/env python3
"""Benchmark results -> Markdown tables and SVG charts (Python 3 standard library only).

    python3 bench/report/make_report.py bench/results -o docs/charts --doc docs/performance.md

Reads, from the files and directories given (directories are walked, sorted by name):

  *.json   Google Benchmark JSON (--benchmark_out_format=json). A file cut off mid-array (a run
           killed by a time limit) is read up to its last whole entry; the report says how many
           entries were recovered.
  *.jsonl  one JSON object per line: render stats (`aperture render --stats`, with
           samples_per_second) or mesh-scale records (bench/mesh_bench.cpp, with triangles).
  *.csv    time to error: header `variant,spp,seconds,rel_mse` (bench/gpu_session.sh).
  *pairs*.txt  interleaved CLI rounds: `ROUND VARIANT SAMPLES_PER_SECOND` per line, # comments.

Other files (README.md, log.txt, tests.txt, ...) are listed as not parsed. A run is a directory
whose name holds a date (YYYY-MM-DD, e.g. bench/results/h100_2026-12-14/): its files form one
section. A file elsewhere is a run of its own. Ratios are only ever taken between rows of the same
file, never across files, runs or devices.

Writes OUT/report.md (every table, one section per run) and OUT/<run>-<kind>.svg. With --doc FILE,
also replaces the text between `<!-- BEGIN report:ID -->` and `<!-- END report -->` in FILE by
fragment ID (the ids are listed in report.md), so prose around generated tables survives
regeneration. Same input, same bytes: nothing depends on the clock, the locale or dict order.

Exit status: 0 on success, 1 on bad input (the message names the file, and the line for jsonl,
csv and txt), 2 on bad usage.
"""

import argparse
import csv
import io
import json
import math
import os
import re
import statistics
import sys
from xml.sax.saxutils import escape

# --------------------------------------------------------------------------------------------
# Errors and formatting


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

# --------------------------------------------------------------------------------------------
# Parsers


def _line_col(text, pos):
    line = text.count("\n", 0, pos) + 1
    col = pos - (text.rfind("\n", 0, pos) + 1) + 1
    return line, col


def parse_gbench(path, text):
    """Google Benchmark JSON -> dict(context, entries, truncated, recovered, note).

    A whole file is parsed with json.loads. A file that ends inside the "benchmarks" array (cut
    off) is read entry by entry up to the last whole one; anything else that fails to parse is
    an error naming the file, line and column."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as whole_error:
        data = None
        first_error = whole_error
    if data is not None:
        if not isinstance(data, dict) or not isinstance(data.get("benchmarks"), list):
            raise InputError(f"{path}: not Google Benchmark JSON (no top-level \"benchmarks\" array)")
        return {"context": data.get("context", {}), "entries": data["benchmarks"],
                "truncated": False, "recovered": len(data["benchmarks"])}

    decoder = json.JSONDecoder()
    end = len(text.rstrip())

    def fail(pos, msg):
        line, col = _line_col(text, pos)
        raise InputError(f"{path}:{line}:{col}: not valid Google Benchmark JSON: {msg}")

    match = re.match(r'\s*\{\s*"context"\s*:\s*', text)
    if not match:
        fail(first_error.pos, first_error.msg)
    try:
        context, pos = decoder.raw_decode(text, match.end())
    except json.JSONDecodeError as e:
        fail(e.pos, e.msg)
    bench = re.compile(r'\s*,\s*"benchmarks"\s*:\s*\[\s*').match(text, pos)
    if not bench:
        fail(pos, 'expected "benchmarks": [ after the context')
    pos = bench.end()
    entries = []
    while True:
        while pos < end and text[pos] in " \t\r\n,":
            pos += 1
        if pos >= end:
            break  # cut off between entries
        if text[pos] == "]":
            # The array closed, so the file is not cut off: the error is elsewhere.
            fail(first_error.pos, first_error.msg)
        try:
            entry, pos = decoder.raw_decode(text, pos)
        except json.JSONDecodeError as e:
            # Cut off inside an entry: the decoder ran out of input (or out of a string).
            if e.pos >= end or e.msg.startswith("Unterminated string"):
                break
            fail(e.pos, e.msg)
        if not isinstance(entry, dict):
            fail(pos, "a benchmarks entry is not an object")
        entries.append(entry)
    return {"context": context, "entries": entries, "truncated": True, "recovered": len(entries)}


def parse_jsonl(path, text):
    records = []
    for number, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as e:
            raise InputError(f"{path}:{number}: not valid JSON: {e.msg} (column {e.colno})") from None
        if not isinstance(record, dict):
            raise InputError(f"{path}:{number}: expected a JSON object per line")
        if "triangles" in record:
            kind = "mesh"
            required = ("triangles", "rays_per_s")
        elif "samples_per_second" in record:
            kind = "render"
            required = ("samples_per_second", "scene")
        else:
            raise InputError(f"{path}:{number}: neither render stats (samples_per_second) "
                             f"nor a mesh record (triangles)")
        for key in required:
            value = record.get(key)
            if key != "scene" and not (isinstance(value, (int, float)) and math.isfinite(value)):
                raise InputError(f"{path}:{number}: \"{key}\" is not a finite number")
        record["_kind"] = kind
        record["_line"] = number
        records.append(record)
    if not records:
        raise InputError(f"{path}: no records")
    kinds = sorted({r["_kind"] for r in records})
    if len(kinds) > 1:
        raise InputError(f"{path}: mixes render stats and mesh records")
    return kinds[0], records


TIME_ERROR_HEADER = ["variant", "spp", "seconds", "rel_mse"]


def parse_time_error_csv(path, text):
    reader = csv.reader(io.StringIO(text))
    rows = []
    header = None
    for row in reader:
        number = reader.line_num
        if not row or all(not c.strip() for c in row):
            continue
        if header is None:
            header = [c.strip() for c in row]
            if header != TIME_ERROR_HEADER:
                raise InputError(f"{path}:{number}: expected the header "
                                 f"{','.join(TIME_ERROR_HEADER)}, got {','.join(header)}")
            continue
        if len(row) != 4:
            raise InputError(f"{path}:{number}: expected 4 fields, got {len(row)}")
        variant = row[0].strip()
        try:
            spp = int(row[1])
            seconds = float(row[2])
            rel_mse = float(row[3])
        except ValueError:
            raise InputError(f"{path}:{number}: spp must be an integer, seconds and rel_mse "
                             f"numbers: {','.join(row)}") from None
        if not variant or spp <= 0 or not (seconds > 0 and math.isfinite(seconds)) \
                or not (rel_mse > 0 and math.isfinite(rel_mse)):
            raise InputError(f"{path}:{number}: need a variant name, spp > 0, seconds > 0 and "
                             f"rel_mse > 0: {','.join(row)}")
        rows.append({"variant": variant, "spp": spp, "seconds": seconds, "rel_mse": rel_mse,
                     "line": number})
    if header is None:
        raise InputError(f"{path}: empty (expected the header {','.join(TIME_ERROR_HEADER)})")
    if not rows:
        raise InputError(f"{path}: header but no rows")
    return rows


def parse_pairs_txt(path, text):
    rows, comments = [], []
    for number, line in enumerate(text.splitlines(), 1):
        stripped = line.strip()
        if not stripped:
            continue
        if stripped.startswith("#"):
            comments.append(stripped.lstrip("#").strip())
            continue
        fields = stripped.split()
        if len(fields) != 3:
            raise InputError(f"{path}:{number}: expected ROUND VARIANT SAMPLES_PER_SECOND")
        try:
            value = float(fields[2])
        except ValueError:
            raise InputError(f"{path}:{number}: samples/s is not a number: {fields[2]}") from None
        if not (value > 0 and math.isfinite(value)):
            raise InputError(f"{path}:{number}: samples/s must be positive")
        rows.append({"round": fields[0], "variant": fields[1], "value": value, "line": number})
    if not rows:
        raise InputError(f"{path}: no rows")
    return comments, rows


def read_text(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise InputError(f"{path}: not UTF-8 text (byte {e.start})") from None


# --------------------------------------------------------------------------------------------
# Discovery


class Run:
    def __init__(self, run_id, path):
        self.id = run_id
        self.path = path          # directory or file, as displayed
        self.files = []           # (kind, display path, parsed)
        self.skipped = []         # display paths not parsed
        self.note = None          # first heading of the run's README.md
        self.commit = None

    def devices(self):
        found = []
        for kind, _, parsed in self.files:
            names = []
            if kind == "gbench":
                ctx = parsed["context"]
                if ctx.get("device"):
                    names.append(ctx["device"] + (f", driver {ctx['driver']}" if ctx.get("driver") else ""))
            elif kind in ("render", "mesh"):
                names.extend(r.get("device") for r in parsed if r.get("device"))
            for name in names:
                if name not in found:
                    found.append(name)
        # Prefer the fuller spelling ("X (driver)") when both appear.
        return [d for d in found if not any(o != d and o.startswith(d + ", driver ") for o in found)]

    def device(self):
        devices = self.devices()
        return "; ".join(devices) if devices else "device not recorded"

    def date(self):
        for kind, _, parsed in self.files:
            if kind == "gbench" and parsed["context"].get("date"):
                return parsed["context"]["date"][:10], "the benchmark context"
        match = DATE_RE.search(os.path.basename(self.path))
        if match:
            return match.group(1), "the name"
        return "date not recorded", None


def classify(path):
    name = os.path.basename(path)
    if name.endswith(".json"):
        return "gbench"
    if name.endswith(".jsonl"):
        return "jsonl"
    if name.endswith(".csv"):
        return "time_error"
    if name.endswith(".txt") and "pairs" in name:
        return "pairs"
    return None


def run_id_for(path):
    parent = os.path.dirname(os.path.abspath(path))
    if DATE_RE.search(os.path.basename(parent)):
        return os.path.basename(parent), parent
    stem = os.path.basename(path).rsplit(".", 1)[0]
    return stem, os.path.abspath(path)


def discover(inputs):
    files = []
    for item in inputs:
        if os.path.isdir(item):
            for root, dirs, names in os.walk(item):
                dirs.sort()
                for name in sorted(names):
                    if not name.startswith("."):
                        files.append(os.path.join(root, name))
        elif os.path.isfile(item):
            files.append(item)
        else:
            raise InputError(f"{item}: no such file or directory")
    seen = set()
    runs = {}
    for path in files:
        key = os.path.abspath(path)
        if key in seen:
            continue
        seen.add(key)
        run_id, run_path = run_id_for(path)
        run = runs.get(run_path)
        if run is None:
            run = runs[run_path] = Run(run_id, display_path(run_path))
        shown = display_path(path)
        kind = classify(path)
        if os.path.basename(path) == "README.md" and run_path != key:
            text = read_text(path)
            heading = next((l.lstrip("#").strip() for l in text.splitlines() if l.startswith("#")), None)
            run.note = heading
            commit = re.search(r"\bcommit ([0-9a-f]{7,40})\b", text)
            run.commit = commit.group(1) if commit else None
        if kind is None:
            run.skipped.append(shown)
            continue
        text = read_text(path)
        if kind == "gbench":
            run.files.append(("gbench", shown, parse_gbench(shown, text)))
        elif kind == "jsonl":
            sub, records = parse_jsonl(shown, text)
            run.files.append((sub, shown, records))
        elif kind == "time_error":
            run.files.append(("time_error", shown, parse_time_error_csv(shown, text)))
        elif kind == "pairs":
            run.files.append(("pairs", shown, parse_pairs_txt(shown, text)))
    # Run ids must be unique (they name the charts): qualify clashes by the parent directory.
    ordered = sorted(runs.values(), key=lambda r: r.path)
    counts = {}
    for run in ordered:
        counts[run.id] = counts.get(run.id, 0) + 1
    for run in ordered:
        if counts[run.id] > 1:
            run.id = run.path.strip("/").replace("/", "_")
    return ordered


# --------------------------------------------------------------------------------------------
# SVG charts

PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000",
           "#F0E442", "#999999"]
MARKERS = ["circle", "square", "triangle", "diamond"]
FONT = "font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\""


def _n(x):
    text = f"{x:.1f}"
    return "0.0" if text == "-0.0" else text


class Svg:
    def __init__(self, width, height):
        self.width, self.height = width, height
        self.parts = []

    def add(self, s):
        self.parts.append(s)

    def text(self, x, y, s, size=12, anchor="start", weight=None, rotate=None, color="#222"):
        extra = f' font-weight="{weight}"' if weight else ""
        if rotate is not None:
            extra += f' transform="rotate({rotate} {_n(x)} {_n(y)})"'
        self.add(f'<text x="{_n(x)}" y="{_n(y)}" font-size="{size}" text-anchor="{anchor}" '
                 f'fill="{color}"{extra}>{escape(s)}</text>')

    def line(self, x1, y1, x2, y2, color="#222", width=1, dash=None):
        d = f' stroke-dasharray="{dash}"' if dash else ""
        self.add(f'<line x1="{_n(x1)}" y1="{_n(y1)}" x2="{_n(x2)}" y2="{_n(y2)}" '
                 f'stroke="{color}" stroke-width="{width}"{d}/>')

    def rect(self, x, y, w, h, fill, stroke=None):
        s = f' stroke="{stroke}"' if stroke else ""
        self.add(f'<rect x="{_n(x)}" y="{_n(y)}" width="{_n(w)}" height="{_n(h)}" fill="{fill}"{s}/>')

    def polyline(self, points, color, width=1.5, dash=None):
        d = f' stroke-dasharray="{dash}"' if dash else ""
        pts = " ".join(f"{_n(x)},{_n(y)}" for x, y in points)
        self.add(f'<polyline points="{pts}" fill="none" stroke="{color}" stroke-width="{width}"{d}/>')

    def marker(self, x, y, shape, color, r=3.5, filled=True):
        fill = color if filled else "white"
        if shape == "circle":
            self.add(f'<circle cx="{_n(x)}" cy="{_n(y)}" r="{_n(r)}" fill="{fill}" stroke="{color}"/>')
        elif shape == "square":
            self.rect(x - r, y - r, 2 * r, 2 * r, fill, color)
        elif shape == "triangle":
            pts = f"{_n(x)},{_n(y - r * 1.2)} {_n(x - r * 1.1)},{_n(y + r * 0.8)} {_n(x + r * 1.1)},{_n(y + r * 0.8)}"
            self.add(f'<polygon points="{pts}" fill="{fill}" stroke="{color}"/>')
        else:
            pts = f"{_n(x)},{_n(y - r * 1.3)} {_n(x + r)},{_n(y)} {_n(x)},{_n(y + r * 1.3)} {_n(x - r)},{_n(y)}"
            self.add(f'<polygon points="{pts}" fill="{fill}" stroke="{color}"/>')

    def render(self):
        head = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width}" height="{self.height}" '
                f'viewBox="0 0 {self.width} {self.height}" {FONT}>')
        return "\n".join([head, f'<rect width="{self.width}" height="{self.height}" fill="white"/>']
                         + self.parts + ["</svg>"]) + "\n"


def _nice_step(span, target=5):
    raw = span / target
    mag = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 2.5, 5, 10):
        if raw <= m * mag:
            return m * mag
    return 10 * mag


class Axis:
    """Maps data to pixels; linear or log (base 10, or 2 for depth-like integer axes)."""

    def __init__(self, lo, hi, p0, p1, log=False, base=10, zero=False):
        self.log, self.base, self.p0, self.p1 = log, base, p0, p1
        if log:
            lo, hi = math.log(lo, base), math.log(hi, base)
            lo, hi = math.floor(lo + 1e-9), math.ceil(hi - 1e-9)
            if hi <= lo:
                hi = lo + 1
        else:
            if zero:
                lo = min(0.0, lo)
            if hi <= lo:
                hi = lo + 1.0
            step = _nice_step(hi - lo)
            lo = math.floor(lo / step + 1e-9) * step
            hi = math.ceil(hi / step - 1e-9) * step
            self.step = step
        self.lo, self.hi = lo, hi

    def __call__(self, v):
        t = (math.log(v, self.base) if self.log else v)
        return self.p0 + (t - self.lo) / (self.hi - self.lo) * (self.p1 - self.p0)

    def ticks(self):
        """[(value, label, major)]"""
        out = []
        if self.log:
            for e in range(int(self.lo), int(self.hi) + 1):
                v = float(self.base) ** e
                out.append((v, _tick_label(v), True))
                if self.base == 10 and self.hi - self.lo <= 4 and e < self.hi:
                    for m in (2, 5):
                        out.append((m * v, _tick_label(m * v), False))
        else:
            n = int(round((self.hi - self.lo) / self.step))
            for i in range(n + 1):
                v = self.lo + i * self.step
                out.append((v, _tick_label(v), True))
        return out


def _tick_label(v):
    if v == 0:
        return "0"
    if abs(v) >= 1000 or abs(v) < 0.01:
        if abs(v) >= 1000:
            number, _, prefix = fmt_si(v, 3).partition(" ")
            if "." in number:
                number = number.rstrip("0").rstrip(".")
            return number + prefix
        return f"{v:.0e}".replace("e-0", "e-")
    return fmt_sig(v, 3).rstrip("0").rstrip(".") if "." in fmt_sig(v, 3) else fmt_sig(v, 3)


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


# --------------------------------------------------------------------------------------------
# Analyses: each returns a list of fragments (id, title, markdown, charts {name: svg})


def _title_suffix(run):
    date, _ = run.date()
    return f"{run.device()}, {date}"


def _short_device(run):
    devices = run.devices()
    if not devices:
        return "device not recorded"
    return "; ".join(d.split(", driver ")[0].split(" (")[0] for d in devices)


# ---- render stats (throughput.jsonl)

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


# ---- time to error (time_error.csv)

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


# ---- Google Benchmark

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


# ---- interleaved pairs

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


# --------------------------------------------------------------------------------------------
# Report


def build(runs, baseline_kernel, baseline_variant):
    """-> (report markdown, fragments {id: (markdown with CHART(name) placeholders)}, charts)"""
    fragments = {}
    charts = {}
    order = []
    for run in runs:
        for kind, path, parsed in run.files:
            if kind == "render":
                frs = analyse_render(run, path, parsed, baseline_kernel)
            elif kind == "mesh":
                frs = analyse_mesh(run, path, parsed)
            elif kind == "time_error":
                frs = analyse_time_error(run, path, parsed, baseline_variant)
            elif kind == "gbench":
                frs = analyse_gbench(run, path, parsed, baseline_kernel)
            else:
                frs = analyse_pairs(run, path, parsed)
            for local_id, title, md, chart_map in frs:
                fid = f"{run.id}/{local_id}"
                stem = os.path.basename(path).rsplit(".", 1)[0]
                canonical = {"render": "throughput", "mesh": "mesh", "time_error": "time_error"}.get(kind)
                odd_name = canonical is not None and stem != canonical and run.path != path
                if odd_name or fid in fragments or any(name in charts for name in chart_map):
                    # Not the file name bench/gpu_session.sh writes, or a second file of the
                    # same kind in one run: name it by its file too.
                    fid = f"{run.id}/{stem}/{local_id}"
                    chart_map = {name.replace(f"{run.id}-", f"{run.id}-{stem}-", 1): svg
                                 for name, svg in chart_map.items()}
                    if fid in fragments:
                        raise InputError(f"{path}: a second {local_id} table in run {run.id}")
                for name in chart_map:
                    md += f"\n![{title}](CHART:{name})\n"
                fragments[fid] = (run, title, md)
                order.append(fid)
                charts.update(chart_map)
    # Index of runs
    index_rows = []
    for run in runs:
        date, source = run.date()
        index_rows.append([f"`{run.id}`", run.device(), date + (f" (from {source})" if source else ""),
                           run.commit or "-", ", ".join(f"`{os.path.basename(p)}`" for _, p, _ in run.files) or "-",
                           ", ".join(f"`{os.path.basename(p)}`" for p in run.skipped) or "-"])
    index = md_table(["run", "device", "date", "commit (run README)", "parsed", "not parsed"], index_rows)
    fragments["runs"] = (None, "Runs", index)
    return order, fragments, charts


def render_fragment(md, link_prefix):
    return re.sub(r"CHART:([A-Za-z0-9_.\-]+)", lambda m: link_prefix + m.group(1), md)


def write_report(out_dir, inputs, order, fragments):
    lines = ["# Aperture benchmark report", "",
             "Generated by `bench/report/make_report.py` from " +
             ", ".join(f"`{display_path(i)}`" for i in inputs) +
             "; do not edit by hand. Fragment ids (for `--doc`) are given in brackets.", "",
             "## Runs [runs]", "", fragments["runs"][2]]
    current = None
    for fid in order:
        run, title, md = fragments[fid]
        if run is not current:
            current = run
            date, _ = run.date()
            lines += [f"## {run.device()} - {date} - `{run.path}`", ""]
            if run.note:
                lines += [f"Run README: *{run.note}*", ""]
        lines += [f"### {title} [{fid}]", "", render_fragment(md, ""), ""]
    text = "\n".join(lines).rstrip("\n") + "\n"
    with open(os.path.join(out_dir, "report.md"), "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


BEGIN_RE = re.compile(r"<!-- BEGIN report:(\S+) -->\n")
END_MARK = "<!-- END report -->"


def update_doc(doc, out_dir, fragments):
    try:
        with open(doc, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise InputError(f"{doc}: cannot read: {e.strerror}") from None
    prefix = os.path.relpath(out_dir, os.path.dirname(os.path.abspath(doc)) or ".").replace(os.sep, "/") + "/"
    out, pos = [], 0
    count = 0
    for m in BEGIN_RE.finditer(text):
        if m.start() < pos:
            continue
        fid = m.group(1)
        end = text.find(END_MARK, m.end())
        if end < 0:
            line = text.count("\n", 0, m.start()) + 1
            raise InputError(f"{doc}:{line}: BEGIN report:{fid} without {END_MARK}")
        if fid not in fragments:
            line = text.count("\n", 0, m.start()) + 1
            raise InputError(f"{doc}:{line}: no fragment {fid} in these results "
                             f"(known: {', '.join(sorted(fragments))})")
        out.append(text[pos:m.end()])
        out.append(render_fragment(fragments[fid][2], prefix).rstrip("\n") + "\n")
        pos = end
        count += 1
    out.append(text[pos:])
    with open(doc, "w", encoding="utf-8", newline="\n") as f:
        f.write("".join(out))
    return count


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("inputs", nargs="+", help="result files or directories (walked recursively)")
    parser.add_argument("-o", "--out", required=True, help="output directory (report.md and the SVGs)")
    parser.add_argument("--doc", help="Markdown file whose BEGIN/END report blocks to refill")
    parser.add_argument("--baseline-kernel", default="generic",
                        help="kernel build the throughput and depth ratios divide by (default generic)")
    parser.add_argument("--baseline-variant", default="megakernel-generic",
                        help="time_error.csv variant the time ratios divide by (default megakernel-generic)")
    args = parser.parse_args(argv)
    try:
        runs = discover(args.inputs)
        if not any(run.files for run in runs):
            raise InputError(f"{', '.join(args.inputs)}: no result files found")
        order, fragments, charts = build(runs, args.baseline_kernel, args.baseline_variant)
        os.makedirs(args.out, exist_ok=True)
        for name in sorted(charts):
            with open(os.path.join(args.out, name), "w", encoding="utf-8", newline="\n") as f:
                f.write(charts[name])
        write_report(args.out, args.inputs, order, fragments)
        filled = update_doc(args.doc, args.out, fragments) if args.doc else None
    except InputError as e:
        print(f"make_report.py: error: {e}", file=sys.stderr)
        return 1
    for run in runs:
        for kind, path, parsed in run.files:
            if kind == "gbench" and parsed["truncated"]:
                print(f"{path}: cut off; recovered {parsed['recovered']} whole entries", file=sys.stderr)
    print(f"{len(runs)} runs, {len(order)} tables, {len(charts)} charts -> {display_path(args.out)}"
          + (f"; {filled} blocks refilled in {display_path(args.doc)}" if args.doc else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
