"""The corpus cross-check: every loadable scene of a folder converted to Mitsuba 3, rendered by
both at a small size, and compared: per pixel (Welch, both images carry variances: Aperture's
independent sampler, Mitsuba's stacked seed runs) and per 8x8 block (image-mean ratio, block
relMSE, worst block), with the converter's named approximations beside each verdict.

  python3 -m aperture_tools.references.corpus [SCENE.txt ...] --out DIR [--res 32x32]
      [--spp 1024] [--mitsuba-spp 64] [--runs 8] [--max-depth 8] [--threads 2] [--table FILE.md]

Without scenes: every *.txt of scenes/upstream/ beside the checkout. Writes DIR/NAME/
(scene.xml, mitsuba.exr, aperture.exr) and DIR/corpus.json; --table writes the markdown table.
Verdicts: "agree" (per-pixel test passed, or image means within 0.5% and block relMSE under 1e-3
where it did not), "differ", "black" (both images black: the scene's warning says why),
"not loadable" (the parser's error), "failed" (a renderer failed).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import time

import numpy as np

from aperture_tools import REPOSITORY_ROOT as ROOT
from aperture_tools import image_metrics, images
from aperture_tools.references import mitsuba_reference

BLOCK = 8
MEAN_TOLERANCE = 0.005   # image means within 0.5% ...
BLOCK_REL_MSE = 1e-3     # ... and 8x8-block relMSE below this: agreement where no pixel test passes
BLACK = 1e-6


def default_scenes():
    folder = os.path.join(ROOT, "scenes", "upstream")
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f.endswith(".txt"))


def approximations(xml_path):
    """The converter's notes in the XML's header: what has no exact Mitsuba counterpart."""
    notes, on = [], False
    with open(xml_path) as f:
        for line in f:
            if "Approximations" in line:
                on = True
            elif on and line.strip().startswith("- "):
                notes.append(line.strip()[2:])
            elif on:
                break
    return notes


def block_stats(a, b):
    """Image-mean ratio a / b per channel, relMSE of the 8x8 block means (eps 0.01 of the
    squared image mean, so black blocks do not dominate) and the worst block's relative error."""
    h, w = a.shape[0] // BLOCK * BLOCK, a.shape[1] // BLOCK * BLOCK
    def blocks(x):
        return x[:h, :w].reshape(h // BLOCK, BLOCK, w // BLOCK, BLOCK, 3).mean(axis=(1, 3))
    ba, bb = blocks(a), blocks(b)
    ma, mb = a.reshape(-1, 3).mean(axis=0), b.reshape(-1, 3).mean(axis=0)
    eps = 0.01 * max(float(np.max(mb)), BLACK) ** 2
    rel = (ba - bb) ** 2 / (bb ** 2 + eps)
    worst = np.abs(ba - bb) / np.maximum(np.abs(bb), 0.1 * max(float(np.max(mb)), BLACK))
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(mb > BLACK, ma / mb, np.nan)
    return {"mean_aperture": ma.tolist(), "mean_mitsuba": mb.tolist(), "mean_ratio": ratio.tolist(),
            "block_rel_mse": float(rel.mean()), "worst_block": float(worst.max())}


def run_scene(scene, args, mitsuba):
    name = os.path.splitext(os.path.basename(scene))[0]
    d = os.path.join(args.out, name)
    os.makedirs(d, exist_ok=True)
    row = {"scene": os.path.relpath(scene, ROOT) if scene.startswith(ROOT) else scene, "name": name}
    xml = os.path.join(d, "scene.xml")
    conv = subprocess.run([args.aperture, "convert", scene, "--to", "mitsuba", "-o", xml, "--res", args.res,
                           "--spp", str(args.mitsuba_spp), "--max-depth", str(args.max_depth)],
                          capture_output=True, text=True)
    if conv.returncode != 0:
        err = (conv.stderr.strip().splitlines() or ["?"])
        row.update(verdict="not loadable", why=next((l for l in err if "error" in l), err[0])[:300])
        return row
    row["approximations"] = approximations(xml)
    with open(xml) as f:
        m = re.search(r'<integrator type="(\w+)"', f.read())
    row["integrator"] = m.group(1) if m else "?"
    ap_exr = os.path.join(d, "aperture.exr")
    start = time.monotonic()
    r = subprocess.run([args.aperture, "render", scene, "--res", args.res, "--spp", str(args.spp), "--max-depth",
                        str(args.max_depth), "--seed", "1", "-o", ap_exr, "--quiet"], capture_output=True, text=True)
    row["aperture_seconds"] = round(time.monotonic() - start, 2)
    row["aperture_warnings"] = [l for l in r.stderr.splitlines() if "warning" in l][:6]
    if r.returncode != 0:
        row.update(verdict="failed", why="aperture: " + r.stderr.strip()[-300:])
        return row
    try:
        opts = argparse.Namespace(scene=scene, out=d, spp=args.mitsuba_spp, runs=args.runs, max_depth=args.max_depth,
                                  threads=args.threads, half=False, aperture=args.aperture)
        width, height = map(int, args.res.split("x"))
        exr, seconds, _ = mitsuba_reference.render_reference(opts, width, height, mitsuba)
        row["mitsuba_seconds"] = round(seconds, 2)
    except (RuntimeError, subprocess.TimeoutExpired) as e:
        row.update(verdict="failed", why="mitsuba: " + str(e)[-300:])
        return row
    a, b = images.read_exr(ap_exr), images.read_exr(exr)
    row.update(block_stats(a.rgb, b.rgb))
    pixel = image_metrics.pixel_test_columns(a, b)
    row["pixel_pass_fraction"], row["pixel_test_passed"] = pixel["pixel_pass_fraction"], pixel["pixel_test_passed"]
    row["mean_z_max"] = pixel["mean_z_max"]
    if max(row["mean_aperture"]) < BLACK and max(row["mean_mitsuba"]) < BLACK:
        row.update(verdict="black", why="; ".join(row["aperture_warnings"]) or "no warning")
        return row
    ratio = np.array(row["mean_ratio"], dtype=float)
    means_ok = bool(np.all(np.isnan(ratio) | (np.abs(ratio - 1.0) <= MEAN_TOLERANCE)))
    blocks_ok = row["block_rel_mse"] < BLOCK_REL_MSE
    if pixel["pixel_test_passed"] is True:
        row["verdict"] = "agree"
    elif means_ok and blocks_ok:
        row["verdict"] = "agree (blocks)"
    else:
        row["verdict"] = "differ"
    return row


def markdown(rows):
    out = ["| scene | verdict | Mitsuba integrator | per-pixel | image means Aperture / Mitsuba - 1 (R, G, B) | "
           "8x8-block relMSE | worst block | approximations (converter) / why |",
           "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if "mean_ratio" in r:
            ratio = ", ".join("n/a" if v is None or v != v else "%+.2f%%" % (100 * (v - 1)) for v in r["mean_ratio"])
            frac = r["pixel_pass_fraction"]
            pix = "%.2f%%" % (100 * frac) if isinstance(frac, float) else str(frac)
            cells = [r.get("integrator", ""), pix, ratio, "%.2g" % r["block_rel_mse"], "%.0f%%" % (100 * r["worst_block"])]
        else:
            cells = [r.get("integrator", ""), "", "", "", ""]
        why = "; ".join(r.get("approximations", [])) if r["verdict"].startswith(("agree", "differ")) else r.get("why", "")
        out.append("| `%s` | %s | %s | %s |" % (r["name"], r["verdict"], " | ".join(cells), why.replace("|", "/")))
    return "\n".join(out) + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m aperture_tools.references.corpus", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenes", nargs="*")
    ap.add_argument("--out", required=True)
    ap.add_argument("--res", default="32x32")
    ap.add_argument("--spp", type=int, default=1024, help="Aperture's samples per pixel")
    ap.add_argument("--mitsuba-spp", type=int, default=64, help="samples per pixel of each Mitsuba run")
    ap.add_argument("--runs", type=int, default=8, help="independent Mitsuba runs (their spread is its variance)")
    ap.add_argument("--max-depth", type=int, default=8)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--table", help="write the markdown table here")
    ap.add_argument("--aperture", default=mitsuba_reference.default_binary("aperture"))
    ap.add_argument("--mitsuba", default=None)
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    mitsuba = args.mitsuba or mitsuba_reference.find_mitsuba()
    rows = []
    for scene in args.scenes or default_scenes():
        row = run_scene(os.path.abspath(scene), args, mitsuba)
        rows.append(row)
        print("%-28s %-15s %s" % (row["name"], row["verdict"],
                                  ", ".join("%.4f" % v for v in row.get("mean_ratio", [])) or row.get("why", "")),
              flush=True)
    with open(os.path.join(args.out, "corpus.json"), "w") as f:
        json.dump(rows, f, indent=1)
    if args.table:
        with open(args.table, "w") as f:
            f.write(markdown(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
