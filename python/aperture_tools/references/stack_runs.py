"""N independent renders of one scene (Mitsuba 3 runs with different seeds, as PFM) become one
estimate: the mean image and the variance of that mean, sum (x_i - mean)^2 / (N (N - 1)) per
pixel-channel, written as an EXR the project's comparisons read (R, G, B, variance.R/G/B).
Its aperture:spp (and reference:runs) is N: the Welch test's degrees of freedom come from the
number of estimates the variance was taken over, not from the samples inside each.

    python3 -m aperture_tools.references.stack_runs OUT.exr [--half] [--meta KEY=VALUE]... RUN.pfm RUN.pfm...

This replaced the C++ tool aperture-stack-runs (validation/references/stack_runs.cpp) with the same
output, bit for bit: sums in float64 in run order, the mean and variance rounded to float32,
then to half with --half; ZIP compression; every --meta as a string attribute.
"""
import argparse
import sys

import numpy as np

from aperture_tools import images


def stack(runs):
    """(mean, variance of the mean) of a list of (H, W, 3) float32 images, as float32."""
    if len(runs) < 2:
        raise ValueError("stacking needs at least two runs, got %d" % len(runs))
    count = float(len(runs))
    total = np.zeros(runs[0].shape, dtype=np.float64)
    for r in runs:  # run order, one addition at a time: the C++ tool's rounding
        total += r
    mean = total / count
    mean32 = mean.astype(np.float32)
    bad = int(np.count_nonzero(~np.isfinite(mean32)))
    if bad:
        raise ValueError("%d non-finite values" % bad)
    squares = np.zeros_like(total)
    for r in runs:
        squares += (r - mean) * (r - mean)
    return mean32, (squares / (count * (count - 1.0))).astype(np.float32)


def stack_files(out, run_paths, half=False, meta=None):
    """Reads the PFM runs, stacks them and writes OUT (EXR); returns the attributes written."""
    runs = []
    for p in run_paths:
        runs.append(images.read_pfm(p).rgb.astype(np.float32))
        if runs[-1].shape != runs[0].shape:
            raise ValueError("%s: size differs from %s" % (p, run_paths[0]))
    mean, variance = stack(runs)
    attributes = dict(meta or {})
    attributes["aperture:spp"] = str(len(runs))
    attributes["reference:runs"] = str(len(runs))
    images.write_exr(out, mean, variance, attributes, half=half)
    return attributes


def _key_value(text):
    key, eq, value = text.partition("=")
    if not eq:
        raise argparse.ArgumentTypeError("--meta expects KEY=VALUE, got %r" % text)
    return key, value


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m aperture_tools.references.stack_runs", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="the EXR to write")
    ap.add_argument("runs", nargs="+", help="two or more PFM runs of the same size")
    ap.add_argument("--half", action="store_true", help="store half float (the stored references do)")
    ap.add_argument("--meta", type=_key_value, action="append", default=[], metavar="KEY=VALUE")
    args = ap.parse_args(argv)
    if len(args.runs) < 2:
        ap.error("at least two runs are needed for a variance")
    try:
        stack_files(args.out, args.runs, args.half, dict(args.meta))
    except (ValueError, RuntimeError) as e:
        print("stack_runs: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
