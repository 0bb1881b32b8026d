"""POV-Ray 3.7 as a reference for Aperture: convert, render both, compare per 8x8 block.

  python3 -m aperture_tools.povray_reference SCENE --mode direct|gi --out DIR [--res WxH] [--spp N] [--max-depth N]
                      [--supersample K] [--supersample-check K2] [--threads T]
                      [--light-samples N] [--radiosity COUNT,ERR,PRETRACE_END] [--image FILE.png]

mode direct: POV-Ray without radiosity, emitters replaced by light_source equivalents,
             against `aperture render --integrator direct` (direct light + specular chains).
             Pass: every 8x8 block and channel within 4 sigma + 1e-3 L + G (sigma from the
             tracer's variance layer, L the POV-Ray block value, G the block's difference
             between POV-Ray on the K and the K2 grid, 0 without --supersample-check).
mode gi:     the same plus POV-Ray radiosity with recursion_limit = max depth - 1, against
             `aperture render --integrator path` at the same max depth. Reports relative
             block errors; the tolerance is stated in converters/README.md.

POV-Ray renders K times larger with no antialiasing and no jitter (-A, deterministic with
+HR) and is box-downsampled: the tracer's jittered box filter, up to where the K x K grid of
pixel centres falls on geometric edges (an edge's coverage off by up to 1/(2K) pixel; G
estimates it). Writes DIR/summary.json.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

import numpy as np

from . import REPOSITORY_ROOT as ROOT
from . import images


def default_binary(name):
    for build in ("build-conv", "build"):
        for sub in ("", "tracer/cli", "converters"):
            p = os.path.join(ROOT, build, sub, name)
            if os.path.exists(p):
                return p
    return name


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    if r.returncode != 0:
        raise RuntimeError("command failed (%d): %s\n%s" % (r.returncode, " ".join(cmd), r.stdout[-4000:]))
    return r.stdout


def render_povray(pov, exr, width, height, threads):
    """Runs povray headless; returns (seconds of wall time, POV-Ray's own log)."""
    cmd = ["povray", "+I" + pov, "+O" + exr, "+W%d" % width, "+H%d" % height, "-A", "-J", "+FE",
           "+HR", "-D", "-P", "+V", "Work_Threads=%d" % threads, "+Q9"]
    start = time.monotonic()
    log = run(cmd)
    seconds = time.monotonic() - start
    if re.search(r"Parse Error|Possible Parse Error|Fatal error", log):
        raise RuntimeError("povray reported an error:\n" + log[-4000:])
    return seconds, log


def block_means(image, size=8):
    h, w, c = image.shape
    hb, wb = h // size, w // size
    return image[:hb * size, :wb * size].reshape(hb, size, wb, size, c).mean(axis=(1, 3))


def compare(aperture, variance, pov, mode, size=8, pov_check=None):
    """pov_check: POV-Ray drawn on a second supersampling grid. Its block differences from pov
    estimate the reference's own error at geometric edges (a K x K grid of pixel centres puts an
    edge's coverage off by up to 1/(2K) of a pixel, whatever the light quality) and are added to
    the tolerance; without it the tolerance assumes an exact reference."""
    a, p = block_means(aperture, size), block_means(pov, size)
    h, w, c = aperture.shape
    hb, wb = h // size, w // size
    # Variance of a block mean of independent pixel means: sum of variances / n^2.
    sigma = np.sqrt(variance[:hb * size, :wb * size].reshape(hb, size, wb, size, c).sum(axis=(1, 3))) / (size * size)
    diff = np.abs(a - p)
    grid = np.zeros_like(p) if pov_check is None else np.abs(block_means(pov_check, size) - p)
    tol = 4.0 * sigma + 1e-3 * np.abs(p) + grid
    rel = diff / np.maximum(np.abs(p), 1e-2 * max(float(p.mean()), 1e-6))
    summary = {
        "blocks": int(a.shape[0] * a.shape[1]),
        "block_size": size,
        "mean_aperture": float(aperture.mean()),
        "mean_povray": float(pov.mean()),
        "image_mean_rel_diff": float((aperture.mean() - pov.mean()) / max(pov.mean(), 1e-12)),
        # Signed median of (Aperture - POV-Ray) / POV-Ray over blocks: the overall bias, robust
        # to the few blocks where an emitter's edge (radiance 15 next to 0) dominates the mean.
        "block_rel_diff_median": float(np.median((a - p) / np.maximum(np.abs(p), 1e-2 * max(float(p.mean()), 1e-6)))),
        "block_rel_err_mean": float(rel.mean()),
        "block_rel_err_p50": float(np.percentile(rel, 50)),
        "block_rel_err_p95": float(np.percentile(rel, 95)),
        "block_rel_err_max": float(rel.max()),
        "z_max": float((diff / np.maximum(sigma, 1e-12)).max()),
        "blocks_within_4sigma_1e-3": float((diff <= tol).mean()),
        "blocks_within_4sigma_1e-3_exact_reference": float((diff <= tol - grid).mean()),
        "reference_grid_error_max": float(grid.max()),
        "image_mean_grid_rel_diff": 0.0 if pov_check is None else
            float(abs(pov_check.mean() - pov.mean()) / max(pov.mean(), 1e-12)),
    }
    if mode == "direct":
        summary["pass"] = bool((diff <= tol).all())
    return summary, a, p


def comparison_image(aperture, pov, path, scale=4.0):
    """Aperture | POV-Ray | |difference| x scale, sRGB, side by side."""
    err = np.abs(aperture - pov).mean(axis=2, keepdims=True).repeat(3, axis=2) * scale
    gap = np.ones((aperture.shape[0], 4, 3), dtype=np.float32)
    images.write_png(path, images.srgb8(np.concatenate([aperture, gap, pov, gap, err], axis=1)))


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m aperture_tools.povray_reference", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene")
    ap.add_argument("--mode", choices=["direct", "gi"], required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--res", default=None, help="WxH (default: the scene's RES)")
    ap.add_argument("--spp", type=int, default=256)
    ap.add_argument("--max-depth", type=int, default=8)
    ap.add_argument("--supersample", type=int, default=4)
    ap.add_argument("--supersample-check", type=int, default=0,
                    help="also render POV-Ray on a K2 x K2 grid; the difference bounds the "
                         "reference's edge error and widens the direct-mode tolerance (0: off)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--light-samples", type=int, default=None,
                    help="light grid per emitter edge (default: the --quality preset's)")
    ap.add_argument("--quality", choices=["preview", "reference"], default="reference",
                    help="`aperture convert --quality` (default reference: the validated setting)")
    ap.add_argument("--radiosity", default=None, help="COUNT,ERROR_BOUND,PRETRACE_END")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--image", default=None, help="write Aperture | POV-Ray | error x4 as PNG")
    ap.add_argument("--aperture", default=default_binary("aperture"))
    args = ap.parse_args(argv)

    os.makedirs(args.out, exist_ok=True)
    if args.res:
        width, height = map(int, args.res.split("x"))
    else:
        m = re.search(r"^\s*RES\s+(\d+)\s+(\d+)", open(args.scene).read(), re.M)
        width, height = int(m.group(1)), int(m.group(2))
    def render_reference(k, name):
        """Converts for a k x k grid per pixel, renders with POV-Ray, box-downsamples."""
        pov = os.path.join(args.out, name + ".pov")
        convert = [args.aperture, "convert", args.scene, "--to", "pov", "-o", pov, "--mode", args.mode,
                   "--res", "%dx%d" % (width * k, height * k), "--max-depth", str(args.max_depth),
                   "--spp", str(args.spp), "--quality", args.quality, "--quiet"]
        if args.light_samples:
            convert += ["--light-samples", str(args.light_samples)]
        if args.radiosity:
            convert += ["--radiosity", args.radiosity]
        run(convert)
        exr = os.path.join(args.out, name + ".exr")
        seconds, log = render_povray(pov, exr, width * k, height * k, args.threads)
        with open(os.path.join(args.out, name + ".log"), "w") as f:
            f.write(log)
        return seconds, images.box_downsample(images.read_exr(exr).rgb, k)

    k, k2 = args.supersample, args.supersample_check
    if k2 == k:
        raise SystemExit("--supersample-check must differ from --supersample (%d)" % k)
    pov_seconds, pov_img = render_reference(k, "povray")
    pov_check = None
    if k2:
        check_seconds, pov_check = render_reference(k2, "povray_check")
        pov_seconds += check_seconds

    ap_exr = os.path.join(args.out, "aperture.exr")
    stats = os.path.join(args.out, "aperture.json")
    start = time.monotonic()
    run([args.aperture, "render", args.scene, "--integrator", "direct" if args.mode == "direct" else "path",
         "--res", "%dx%d" % (width, height), "--spp", str(args.spp), "--max-depth", str(args.max_depth),
         "--seed", str(args.seed), "-o", ap_exr, "--stats", stats, "--quiet"])
    ap_seconds = time.monotonic() - start
    rendered = images.read_exr(ap_exr)
    ap_img, ap_var = rendered.rgb, rendered.variance

    summary, _, _ = compare(ap_img, ap_var, pov_img, args.mode, pov_check=pov_check)
    device = json.load(open(stats)).get("device", "?") if os.path.exists(stats) else "?"
    summary.update({
        "scene": args.scene, "mode": args.mode, "width": width, "height": height, "spp": args.spp,
        "max_depth": args.max_depth, "supersample": k, "supersample_check": k2, "light_samples": args.light_samples, "quality": args.quality,
        "radiosity": args.radiosity or "1600,0.15,0.005", "povray_threads": args.threads,
        "povray_seconds": round(pov_seconds, 3), "aperture_seconds": round(ap_seconds, 3),
        "aperture_device": device, "date": time.strftime("%Y-%m-%d"),
    })
    if args.image:
        comparison_image(ap_img, pov_img, args.image)
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print(json.dumps(summary, indent=2))
    return 0 if summary.get("pass", True) else 1


if __name__ == "__main__":  # python3 -m aperture_tools.povray_reference
    sys.exit(main())
