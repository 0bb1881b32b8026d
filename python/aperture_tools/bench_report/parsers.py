"""Input parsers for the bench report: Google Benchmark JSON (also when cut off), jsonl render stats
or mesh records, time_error.csv and interleaved pairs txt. Each takes the display path (for the
messages) and the text, and raises InputError naming the file (and the line) on bad input."""

import csv
import io
import json
import math
import re

from .formatting import InputError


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
