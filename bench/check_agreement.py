#!/usr/bin/env python3
"""Checks that benchmark rows agree with real renders: for each row of a Google Benchmark
executable (bench_render.h rows, whose label names the scene file and the `aperture render`
flags of the same render), the row's samples per second against the CLI's --stats
samples_per_second for those flags, in interleaved rounds: the median of the rounds' ratios.

  bench/check_agreement.py --bench build/bench/aperture_wavefront_bench \
      --aperture build/aperture --filter 'BM_Wavefront/defaults/sample_closed/' [--rounds 3]

Prints one line a row and a closing 'N passed, N failed' line; exits 1 when a row's ratio is
off by more than --tolerance (default 0.10), 2 on a usage error or a failed run.
"""
import argparse
import json
import os
import re
import shlex
import statistics
import subprocess
import sys
import tempfile


def run(cmd, env=None):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if p.returncode != 0:
        sys.exit(f"check_agreement: {' '.join(map(shlex.quote, cmd))} failed "
                 f"({p.returncode}):\n{p.stdout}{p.stderr}")
    return p.stdout


def row_names(bench, pattern):
    out = run([*bench, "--benchmark_list_tests", f"--benchmark_filter={pattern}"])
    return [line.strip() for line in out.splitlines() if line.strip()]


def bench_row(bench, name):
    """(samples per second, label) of one run of the row."""
    out = run([*bench, f"--benchmark_filter=^{name}$", "--benchmark_format=json",
               "--benchmark_min_time=0.01"])
    rows = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    if len(rows) != 1:
        sys.exit(f"check_agreement: {name}: expected one result, got {len(rows)}")
    return rows[0]["samples_per_second"], rows[0].get("label", "")


def parse_label(name, label):
    m = re.match(r"scene=(\S+) flags=(.*?) build=", label)
    if not m:
        sys.exit(f"check_agreement: {name}: label names no scene and flags: {label!r}")
    return m.group(1), shlex.split(m.group(2))


def cli_render(aperture, scene, flags, tmp):
    stats = os.path.join(tmp, "stats.json")
    run([*aperture, "render", scene, *flags, "--quiet", "-o", os.path.join(tmp, "r.exr"),
         "--stats", stats])
    with open(stats) as f:
        return json.load(f)["samples_per_second"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bench", required=True,
                    help="the benchmark executable (a command line: '.gpu/run.sh NAME' too)")
    ap.add_argument("--aperture", required=True, help="the aperture executable, likewise")
    ap.add_argument("--filter", required=True, help="Google Benchmark filter of the rows")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--tolerance", type=float, default=0.10)
    ap.add_argument("--retries", type=int, default=1,
                    help="rows outside the tolerance get this many more sets of rounds, "
                         "their medians taken over all runs (a shared machine's noise)")
    ap.add_argument("--json", help="write the rows' medians and ratios here")
    a = ap.parse_args()
    a.bench, a.aperture = shlex.split(a.bench), shlex.split(a.aperture)
    names = row_names(a.bench, a.filter)
    if not names:
        print(f"check_agreement: no row matches {a.filter!r}", file=sys.stderr)
        return 2
    bench_rates = {n: [] for n in names}
    cli_rates = {n: [] for n in names}
    # Each round's two runs are adjacent in time: the median of their ratios cancels the
    # load of a shared machine that drifts between rounds.
    def ratio_of(n):
        return statistics.median(b / c if c > 0 else float("inf")
                                 for b, c in zip(bench_rates[n], cli_rates[n]))

    with tempfile.TemporaryDirectory() as tmp:
        todo = names
        for attempt in range(1 + a.retries):
            for _ in range(a.rounds):
                for n in todo:
                    rate, label = bench_row(a.bench, n)
                    bench_rates[n].append(rate)
                    scene, flags = parse_label(n, label)
                    cli_rates[n].append(cli_render(a.aperture, scene, flags, tmp))
            todo = [n for n in names if abs(ratio_of(n) - 1.0) > a.tolerance]
            if not todo:
                break
    passed = failed = 0
    results = []
    for n in names:
        b, c = statistics.median(bench_rates[n]), statistics.median(cli_rates[n])
        ratio = ratio_of(n)
        ok = abs(ratio - 1.0) <= a.tolerance
        passed += ok
        failed += not ok
        results.append({"row": n, "bench_samples_per_second": b, "cli_samples_per_second": c,
                        "ratio": ratio, "bench_runs": bench_rates[n], "cli_runs": cli_rates[n]})
        print(f"{'ok  ' if ok else 'FAIL'} {n}: benchmark {b / 1e6:.3f} M/s, "
              f"aperture render {c / 1e6:.3f} M/s (medians), ratio {ratio:.3f} "
              f"(median of {len(cli_rates[n])} paired runs)")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(results, f, indent=1)
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
