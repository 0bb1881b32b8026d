"""Benchmark results -> Markdown tables and SVG charts (matplotlib).

    PYTHONPATH=python python3 -m aperture_tools.bench_report bench/results -o docs/charts --doc docs/performance.md

Reads, from the files and directories given (directories are walked, sorted by name):

  *.json   Google Benchmark JSON (--benchmark_out_format=json). A file cut off mid-array (a run
           killed by a time limit) is read up to its last whole entry; the report says how many
           entries were recovered.
  *.jsonl  one JSON object per line: render stats (`aperture render --stats`, with
           samples_per_second) or mesh-scale records (bench/mesh_bench.cpp, with triangles).
  *.csv    time to error: header `variant,spp,seconds,rel_mse` (bench/sessions/gpu_session.sh).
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

# The work lives in the sibling modules: formatting (errors, numbers, tables), parsers (one per
# input format), discovery (files -> runs), charts (matplotlib), analyse_* (tables and charts per
# input kind), build_report (fragment ids, report.md) and refill_doc (--doc).

import argparse
import os
import sys

from .build_report import build, write_report
from .discovery import discover
from .formatting import InputError, display_path
from .refill_doc import update_doc


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m aperture_tools.bench_report", description=__doc__.split("\n\n")[0],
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
        print(f"bench_report: error: {e}", file=sys.stderr)
        return 1
    for run in runs:
        for kind, path, parsed in run.files:
            if kind == "gbench" and parsed["truncated"]:
                print(f"{path}: cut off; recovered {parsed['recovered']} whole entries", file=sys.stderr)
    print(f"{len(runs)} runs, {len(order)} tables, {len(charts)} charts -> {display_path(args.out)}"
          + (f"; {filled} blocks refilled in {display_path(args.doc)}" if args.doc else ""))
    return 0

