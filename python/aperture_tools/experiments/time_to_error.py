"""Time to a given relMSE, per variant (sampler x light sampling, optionally adaptive), on whatever device
`aperture render` picks: renders the scene at increasing spp, measures each render's relMSE
against a reference EXR with the reference's own noise taken off (its variance layer,
image_metrics.reference_noise), and interpolates the render time at which the target is
reached, in log-log between the two renders around it.

  python3 -m aperture_tools.experiments.time_to_error SCENE --reference REF.exr
      [--target 1e-3] [--spp 64,256,1024] [--variant independent/area ...] [--res WxH]
      [--repeat N] [--aperture 'CMD'] [--flags '--kernel baked'] [--json OUT.json] [--work DIR]
  A variant is SAMPLER/LIGHT_SAMPLING, or SAMPLER/LIGHT_SAMPLING/adaptive for --adaptive
  (independent only). --repeat N measures each variant N times with other seeds and reports
  the median time; the table gives each variant's median over the first variant's, so one run
  measures the ratio.
  --reference-spp N renders the reference first (independent/area, seed 1000003) when
  REF.exr does not exist.

A render's time is its samples over its measured rate (the --stats samples_per_second: the
batches, not start-up or kernel compilation; with --adaptive, the pilot and the counts' read-back
too, since spp there is the whole budget, pilot included). Where no render reaches the target the time is
extrapolated from the nearest render by relMSE ~ 1 / time and marked so. Runs where
OpenImageIO is missing (the GPU machine): the renderer's own EXRs (ZIP, float) are then read
by a small reader here. Exit status: 0 done, 1 a render failed, 2 bad usage."""
import argparse
import json
import math
import os
import shlex
import statistics
import struct
import subprocess
import sys
import tempfile
import zlib

import numpy as np

from .. import image_metrics

DEFAULT_VARIANTS = ["independent/area", "independent/solid-angle", "sobol/area", "sobol/solid-angle"]


def _read_exr_minimal(path):
    """(rgb, variance or None) of a scanline EXR with float or half channels, uncompressed or
    ZIP (what tracer/io/exr_io.cpp writes)."""
    b = open(path, "rb").read()
    if struct.unpack_from("<I", b, 0)[0] != 20000630:
        raise RuntimeError("%s: not an EXR file" % path)
    i, attrs = 8, {}
    while b[i] != 0:
        name_end = b.index(0, i)
        type_end = b.index(0, name_end + 1)
        size = struct.unpack_from("<i", b, type_end + 1)[0]
        attrs[b[i:name_end].decode()] = (b[name_end + 1:type_end].decode(), b[type_end + 5:type_end + 5 + size])
        i = type_end + 5 + size
    i += 1
    channels, raw, j = [], attrs["channels"][1], 0
    while raw[j] != 0:
        end = raw.index(0, j)
        channels.append((raw[j:end].decode(), struct.unpack_from("<i", raw, end + 1)[0]))
        j = end + 1 + 16
    x0, y0, x1, y1 = struct.unpack_from("<iiii", attrs["dataWindow"][1])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    compression = attrs["compression"][1][0]
    lines = {0: 1, 2: 1, 3: 16}.get(compression)
    if lines is None:
        raise RuntimeError("%s: compression %d is not read here (install OpenImageIO)" % (path, compression))
    chunks = (height + lines - 1) // lines
    offsets = struct.unpack_from("<%dQ" % chunks, b, i)
    sizes = [4 if t == 2 else 2 for _, t in channels]
    planes = {name: np.zeros((height, width), np.float64) for name, _ in channels}
    for c, off in enumerate(offsets):
        y, n = struct.unpack_from("<ii", b, off)
        data = b[off + 8:off + 8 + n]
        rows = min(lines, y1 + 1 - y)
        expected = rows * width * sum(sizes)
        if compression != 0 and n < expected:
            t = np.frombuffer(zlib.decompress(data), np.uint8).astype(np.int64)
            t = np.cumsum(np.concatenate([t[:1], t[1:] - 128])) & 0xFF  # undo the predictor
            half = (len(t) + 1) // 2
            out = np.empty(len(t), np.uint8)
            out[0::2], out[1::2] = t[:half], t[half:]
            data = out.tobytes()
        pos = 0
        for r in range(rows):
            for (name, ptype), size in zip(channels, sizes):
                row = np.frombuffer(data, "<f4" if ptype == 2 else "<f2", width, pos)
                planes[name][y - y0 + r] = row
                pos += width * size

    def stack(prefix):
        if not all(prefix + ch in planes for ch in "RGB"):
            return None
        return np.stack([planes[prefix + ch] for ch in "RGB"], axis=2)

    return stack(""), stack("variance.")


def read_exr(path):
    try:
        from .. import images
        if images.oiio is not None:
            img = images.read_exr(path)
            return img.rgb, img.variance
    except ImportError:
        pass
    return _read_exr_minimal(path)


def time_to_target(points, target):
    """points: [(seconds, rel_mse)] by increasing seconds. (seconds, how) where how is
    'interpolated' (log-log between the two renders around the target) or 'extrapolated'
    (relMSE ~ 1 / time from the nearest render); (nan, 'no data') without usable points."""
    pts = [(t, e) for t, e in points if t > 0 and e > 0 and math.isfinite(e)]
    if not pts:
        return float("nan"), "no data"
    for (t0, e0), (t1, e1) in zip(pts, pts[1:]):
        if e0 > target >= e1:
            if e0 == e1:
                return t1, "interpolated"
            f = (math.log(target) - math.log(e0)) / (math.log(e1) - math.log(e0))
            return math.exp(math.log(t0) + f * (math.log(t1) - math.log(t0))), "interpolated"
    if pts[0][1] <= target:
        t, e = pts[0]
    else:
        t, e = pts[-1]
    return t * e / target, "extrapolated"


class Renderer:
    def __init__(self, command, scene, res, flags, work):
        self.command, self.scene, self.res, self.flags, self.work = command, scene, res, flags, work

    def render(self, name, spp, seed, extra):
        exr = os.path.join(self.work, name + ".exr")
        stats = os.path.join(self.work, name + ".json")
        cmd = self.command + ["render", self.scene, "--spp", str(spp), "--seed", str(seed), "--quiet",
                              "-o", exr, "--stats", stats] + (["--res", self.res] if self.res else [])
        cmd += self.flags + extra
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError("render failed (%s): %s" % (" ".join(cmd), r.stderr.strip()[-400:]))
        with open(stats) as f:
            return exr, json.load(f)


def variant_flags(variant):
    """SAMPLER[/LIGHT_SAMPLING[/adaptive]] as render flags; ValueError for anything else."""
    parts = variant.split("/")
    if not parts[0] or len(parts) > 3 or (len(parts) == 3 and parts[2] != "adaptive"):
        raise ValueError("variant %r: expected SAMPLER/LIGHT_SAMPLING[/adaptive]" % variant)
    flags = ["--sampler", parts[0]]
    if len(parts) > 1 and parts[1]:
        flags += ["--light-sampling", parts[1]]
    if len(parts) == 3:
        flags.append("--adaptive")
    return flags


def measure(renderer, reference_path, variants, spps, target, seed=1, repeat=1):
    """Each variant's renders at every spp, `repeat` times with other seeds (repetition r adds
    100003 r to every seed; r = 0 is the single run's seeds); time_to_target is the median of
    the repetitions' times, ratio its quotient by the first variant's."""
    ref_rgb, ref_var = read_exr(reference_path)
    _, noise_rel = image_metrics.reference_noise(ref_rgb, ref_var)
    if not math.isfinite(noise_rel):
        raise RuntimeError("%s has no variance layer: its own noise cannot be taken off" % reference_path)
    rows = {variant: [] for variant in variants}
    times = {variant: [] for variant in variants}
    # Repetition by repetition, every variant in each, so that a change in the device's load
    # (a shared CPU) falls on all variants alike rather than on the last one.
    for r in range(repeat):
        for v, variant in enumerate(variants):
            reps = []
            for k, spp in enumerate(spps):
                name = "%s_%d" % (variant.replace("/", "_"), spp) + ("_r%d" % r if r else "")
                exr, stats = renderer.render(name, spp, seed + 1000 * v + k + 100003 * r, variant_flags(variant))
                rgb, _ = read_exr(exr)
                rel = image_metrics.error_metrics(rgb, ref_rgb)["rel_mse"] - noise_rel
                samples = float(stats["width"]) * float(stats["height"]) * spp
                reps.append({"spp": spp, "repeat": r, "rel_mse": rel, "rel_mse_x_spp": rel * spp,
                             "samples_per_second": stats["samples_per_second"],
                             "seconds": samples / stats["samples_per_second"],
                             "wall_seconds": stats["seconds"], "device": stats.get("device", "")})
                if "adaptive" in stats:
                    reps[-1]["adaptive"] = stats["adaptive"]
            times[variant].append(time_to_target([(x["seconds"], x["rel_mse"]) for x in reps], target))
            rows[variant] += reps
    results = []
    for variant in variants:
        finite = [t for t, _ in times[variant] if math.isfinite(t)]
        t = statistics.median(finite) if finite else float("nan")
        hows = sorted(set(h for _, h in times[variant]))
        results.append({"variant": variant, "time_to_target": t, "how": "/".join(hows),
                        "times": [x for x, _ in times[variant]], "renders": rows[variant]})
    for v in results:
        base = results[0]["time_to_target"]
        v["ratio"] = v["time_to_target"] / base if base > 0 else float("nan")
    return {"target_rel_mse": target, "reference": reference_path, "reference_noise_rel_mse": noise_rel,
            "repeat": repeat, "variants": results}


def print_table(result, out=sys.stdout):
    device = next((r["device"] for v in result["variants"] for r in v["renders"]), "?")
    print("time to relMSE %g on %s (reference noise %.3g taken off)" % (
        result["target_rel_mse"], device, result["reference_noise_rel_mse"]), file=out)
    repeat = result.get("repeat", 1)
    print("%-30s %12s %10s %14s %14s  %s" % ("variant", "seconds" if repeat == 1 else "median s", "ratio",
                                             "relMSE x spp", "samples/s", "how"), file=out)
    for v in result["variants"]:
        last = v["renders"][-1]
        print("%-30s %12.4g %10.3f %14.3g %14.4g  %s" % (v["variant"], v["time_to_target"], v["ratio"],
                                                         last["rel_mse_x_spp"], last["samples_per_second"],
                                                         v["how"]), file=out)
    if repeat > 1:
        for v in result["variants"]:
            print("  %s: %s s" % (v["variant"], ", ".join("%.4g" % t for t in v["times"])), file=out)


def main(argv=None, prog="time_to_error"):
    p = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    p.add_argument("scene")
    p.add_argument("--reference", required=True, help="reference EXR with a variance layer")
    p.add_argument("--reference-spp", type=int, default=0, help="render the reference at N spp if missing")
    p.add_argument("--target", type=float, default=1e-3)
    p.add_argument("--spp", default="64,256,1024", help="comma-separated, increasing")
    p.add_argument("--variant", action="append", help="SAMPLER/LIGHT_SAMPLING[/adaptive] (repeatable)")
    p.add_argument("--repeat", type=int, default=1, help="runs per variant, other seeds; the median time")
    p.add_argument("--res", default="")
    p.add_argument("--aperture", default="", help="command that runs aperture (default: the build's)")
    p.add_argument("--flags", default="", help="extra render flags for every render")
    p.add_argument("--json", default="")
    p.add_argument("--work", default="", help="folder for the renders (default: a temporary one)")
    args = p.parse_args(argv)
    try:
        spps = [int(s) for s in args.spp.split(",") if s]
    except ValueError:
        p.error("--spp: comma-separated integers, got %r" % args.spp)
    if not spps or any(b <= a for a, b in zip(spps, spps[1:])) or spps[0] <= 0:
        p.error("--spp: positive and increasing, got %r" % args.spp)
    if args.target <= 0:
        p.error("--target must be positive")
    if args.repeat < 1:
        p.error("--repeat must be at least 1")
    for variant in args.variant or []:
        try:
            variant_flags(variant)
        except ValueError as e:
            p.error(str(e))
    if args.aperture:
        command = shlex.split(args.aperture)
    else:
        from .job_runner import find_aperture
        command = [find_aperture()]
    work = args.work or tempfile.mkdtemp(prefix="time_to_error_")
    os.makedirs(work, exist_ok=True)
    renderer = Renderer(command, args.scene, args.res, shlex.split(args.flags), work)
    try:
        if not os.path.exists(args.reference):
            if args.reference_spp <= 0:
                p.error("%s does not exist (pass --reference-spp N to render it)" % args.reference)
            exr, _ = renderer.render("reference", args.reference_spp, 1000003, variant_flags("independent/area"))
            os.replace(exr, args.reference)
        result = measure(renderer, args.reference, args.variant or DEFAULT_VARIANTS, spps, args.target,
                         repeat=args.repeat)
    except RuntimeError as e:
        print("time_to_error: %s" % e, file=sys.stderr)
        return 1
    print_table(result)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
