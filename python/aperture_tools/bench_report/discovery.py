"""Discovery for the bench report: walk the inputs, group the files into runs (a directory whose
name holds a date, or a file on its own), parse each by its name, and say what a run was measured
on and when."""

import json
import os
import re

from .formatting import DATE_RE, InputError, display_path
from .parsers import (TIME_ERROR_HEADER, parse_gbench, parse_jsonl, parse_pairs_txt,
                      parse_time_error_csv, read_text)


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


def another_kind(kind, text):
    """Whether a whole file of this extension is plainly some other record: a JSON document
    that is not Google Benchmark output (a render's --stats file), or a CSV with another header
    (an experiment's results, a sampler table). Those are listed as not parsed; a cut-off or
    damaged benchmark file is still an error."""
    if kind == "gbench":
        try:
            data = json.loads(text)
        except json.JSONDecodeError:
            return False
        return not (isinstance(data, dict) and "benchmarks" in data)
    if kind == "time_error":
        first = next((l for l in text.splitlines() if l.strip()), "")
        return [c.strip() for c in first.split(",")] != TIME_ERROR_HEADER
    return False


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
        if another_kind(kind, text):
            run.skipped.append(shown)
            continue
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


# How a run is named in the chart titles (shared by the analyses).

def _title_suffix(run):
    date, _ = run.date()
    return f"{run.device()}, {date}"


def _short_device(run):
    devices = run.devices()
    if not devices:
        return "device not recorded"
    return "; ".join(d.split(", driver ")[0].split(" (")[0] for d in devices)
